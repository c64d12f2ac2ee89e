# A vkphong image for CI jobs: Debian 12, the .deb and lavapipe, no compilers. Build the .deb
# first (cmake --build build --target package), then, from the build folder:
#   docker build -f ../packaging/Dockerfile -t vkphong .
# The RUN line that starts with "vkphong" is also run by the test install.deb on the unpacked
# package, so the image's smoke test is one the suite runs.
FROM debian:12-slim
COPY vkphong_*.deb /tmp/
RUN apt-get update \
 && apt-get install -y --no-install-recommends /tmp/vkphong_*.deb mesa-vulkan-drivers vulkan-validationlayers \
 && rm -rf /var/lib/apt/lists/* /tmp/vkphong_*.deb
ENV XDG_RUNTIME_DIR=/tmp/vkphong-runtime
RUN mkdir -m 700 /tmp/vkphong-runtime
WORKDIR /work
RUN vkphong --version -v && vkphong render --validation --size 160x90 -o smoke.png && rm smoke.png
ENTRYPOINT ["vkphong"]
