#!/usr/bin/env bash
# Quick start 1: set up (packages, Release build) and render the default scene headless to
# out/default.png at 1280x720.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/tools/setup.sh"
mkdir -p "$root/out"
"$root/build/vkphong" render --size 1280x720 -o "$root/out/default.png" >/dev/null
echo "$root/out/default.png"
