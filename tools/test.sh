#!/usr/bin/env bash
# Quick start 2: set up (packages, Release build) and run the whole test suite through CTest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/tools/setup.sh"
cd "$root/build"
ctest --output-on-failure -j "$(nproc)" "$@"
