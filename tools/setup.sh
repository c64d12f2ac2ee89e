#!/usr/bin/env bash
# Shared first step of tools/demo.sh and tools/test.sh: installs the Debian 12 packages that are
# missing, then configures and builds Release in build/ with warnings as errors. Idempotent: a
# second run installs nothing and rebuilds only what changed.
#   VKPHONG_SETUP=demo  (tools/demo.sh) only what building and running vkphong needs, and only the
#                       vkphong target; a first configure leaves the tests out (no GoogleTest)
#   otherwise           (tools/test.sh) everything the tests need too (the .deb test runs cpack,
#                       whose dpkg-shlibdeps step needs dpkg-dev and file), and every target
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
mode="${VKPHONG_SETUP:-test}"
packages=(
  build-essential cmake ninja-build pkg-config
  libvulkan-dev mesa-vulkan-drivers glslang-tools glslang-dev
  libglfw3-dev libglm-dev libtinygltf-dev libstb-dev
  libcli11-dev nlohmann-json3-dev zlib1g-dev
  libdraco-dev libmeshoptimizer-dev libwebp-dev libtinyobjloader-dev libturbojpeg0-dev libspng-dev
  libimgui-dev
)
if [[ $mode != demo ]]; then
  packages+=(
    vulkan-validationlayers libgtest-dev
    xvfb xauth chromium python3 # chromium: the report test's browser, and SwiftShader (the second driver)
    clang libclang-rt-14-dev valgrind
    lintian dpkg-dev file
  )
fi

missing=()
for package in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$package")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}" >&2
  sudo_cmd=()
  if [[ $(id -u) -ne 0 ]]; then
    command -v sudo >/dev/null || { echo "error: need root or sudo to install ${missing[*]}" >&2; exit 1; }
    sudo_cmd=(sudo)
  fi
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# The one-node Slurm the tests start (label slurm): its packages too, so that no test downloads.
if [[ $mode != demo ]]; then
  if [[ $(id -u) -eq 0 ]]; then
    "$root/tools/local-slurm.sh" install
  elif command -v sudo >/dev/null; then
    sudo "$root/tools/local-slurm.sh" install
  fi
fi

# The Vulkan loader wants a private runtime directory.
if [[ -z "${XDG_RUNTIME_DIR:-}" || ! -d "${XDG_RUNTIME_DIR}" ]]; then
  export XDG_RUNTIME_DIR="/tmp/vkphong-runtime-$(id -u)"
  mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
fi

# Configured on every run (a second or two when nothing changed), so that a build/ made before an
# option was set here gets it as well.
if [[ $mode == demo ]]; then
  tests=()
  [[ -f "$root/build/CMakeCache.txt" ]] || tests=(-DVKPHONG_TESTS=OFF)
  cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DVKPHONG_WERROR=ON "${tests[@]}" >/dev/null
  cmake --build "$root/build" --target vkphong
else
  cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DVKPHONG_WERROR=ON -DVKPHONG_TESTS=ON \
    >/dev/null
  cmake --build "$root/build"
fi
