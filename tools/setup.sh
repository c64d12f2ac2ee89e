#!/usr/bin/env bash
# Shared first step of tools/demo.sh and tools/test.sh: installs the Debian 12 packages the build
# and the tests need (only those missing), then configures and builds Release in build/ with
# warnings as errors. Idempotent: a second run installs nothing and rebuilds only what changed.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
packages=(
  build-essential cmake ninja-build pkg-config
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers glslang-tools glslang-dev
  libglfw3-dev libglm-dev libtinygltf-dev libstb-dev
  libcli11-dev nlohmann-json3-dev libgtest-dev zlib1g-dev
  libdraco-dev libmeshoptimizer-dev libwebp-dev libtinyobjloader-dev libturbojpeg0-dev libspng-dev
  libimgui-dev
  xvfb xauth chromium python3
  clang libclang-rt-14-dev valgrind
)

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

# The Vulkan loader wants a private runtime directory.
if [[ -z "${XDG_RUNTIME_DIR:-}" || ! -d "${XDG_RUNTIME_DIR}" ]]; then
  export XDG_RUNTIME_DIR="/tmp/vkphong-runtime-$(id -u)"
  mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
fi

# Configured on every run (a second or two when nothing changed), so that a build/ made before an
# option was set here gets it as well.
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DVKPHONG_WERROR=ON >/dev/null
cmake --build "$root/build"
