#!/usr/bin/env bash
# Quick start 2: set up (packages, Release build) and run the whole test suite through CTest,
# then the same suite built with AddressSanitizer and UndefinedBehaviorSanitizer (Debug, in
# build-asan/), then a deterministic run of every fuzz target (clang, build-fuzz/). Every build treats
# warnings as errors.
# The Release pass includes the tests on a one-node Slurm (label slurm): tools/setup.sh installs
# its packages (tools/local-slurm.sh install), CTest's fixture starts it with tools/local-slurm.sh
# and stops it afterwards.
# VKPHONG_TEST_RELEASE_ONLY=1 skips the sanitizer and fuzz passes for a quick local run.
#
#   tools/test.sh --quick [CTEST_ARGS...]   the inner loop: the Release build, then its unit and
#                                           command-line tests (labels unit and cli), not the slow
#                                           sweeps and soaks, the golden, corpus or fuzz tests
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
quick=0
if [[ ${1:-} == --quick ]]; then
  quick=1
  shift
fi
source "$root/tools/setup.sh"
if ((quick)); then
  cd "$root/build" && exec ctest --output-on-failure -j "$(nproc)" -L '^(unit|cli)$' "$@"
fi
(cd "$root/build" && ctest --output-on-failure -j "$(nproc)" "$@")

if [[ "${VKPHONG_TEST_RELEASE_ONLY:-0}" != 1 ]]; then
  cmake -S "$root" -B "$root/build-asan" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DVKPHONG_SANITIZE=ON \
    -DVKPHONG_WERROR=ON >/dev/null
  cmake --build "$root/build-asan"
  # Leak checking is off for the tests that load a Vulkan driver (lavapipe and the validation
  # layer are unloaded before LeakSanitizer looks); the CPU-only tests and one render turn it on.
  (cd "$root/build-asan" && ASAN_OPTIONS=detect_leaks=0 ctest --output-on-failure -j "$(nproc)" "$@")

  # Every libFuzzer target for a fixed number of inputs from a fixed seed (tests/cmake/fuzz.cmake),
  # seeded from the shared corpus; a crash fails the run and the crasher is kept under
  # build-fuzz/artifacts/.
  VKPHONG_WERROR=ON "$root/tools/fuzz.sh" build
  (cd "$root/build-fuzz" && ctest --output-on-failure -j "$(nproc)" -R '^fuzz\.run\.')
fi
