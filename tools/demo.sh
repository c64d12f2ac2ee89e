#!/usr/bin/env bash
# Quick start 1: install what building and running vkphong needs, build the vkphong target (Release)
# and render the default scene headless to out/default.png at 1280x720. tools/test.sh adds the rest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VKPHONG_SETUP=demo source "$root/tools/setup.sh"
mkdir -p "$root/out"
"$root/build/vkphong" render --size 1280x720 -o "$root/out/default.png" >/dev/null
echo "$root/out/default.png"
