#!/usr/bin/env bash
# Re-renders the golden images (tests/golden/NAME.png) from their descriptors (tests/scenes/NAME.json)
# and replaces those that changed, printing for each what changed and where its heatmap is.
#
#   tools/update-goldens.sh [-B BUILD_DIR] [NAME...]     (default: build-golden, every case)
#
# The new renders and their heatmaps stay in BUILD_DIR/golden-update/ for review: look at every
# heatmap (and the new image) before committing a golden; git diff --stat tests/golden shows
# which ones this replaced. Cross-check descriptors (with "compare_with") have no golden of
# their own and are skipped.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build-golden
if [[ ${1:-} == -B ]]; then
  [[ $# -ge 2 ]] || { echo "usage: $0 [-B BUILD_DIR] [NAME...]" >&2; exit 2; }
  build=$(realpath -m "$2")
  shift 2
fi

# Build if needed: ninja/make do nothing when the executable is up to date.
if [[ ! -f $build/CMakeCache.txt ]]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$build" --target vkphong
exe=$build/vkphong

if [[ $# -eq 0 ]]; then
  set -- "$root"/tests/scenes/*.json
else
  set -- "${@/#/$root/tests/scenes/}"
  set -- "${@/%/.json}"
fi

work=$build/golden-update
rm -rf "$work"
mkdir -p "$work" "$root/tests/golden"
# Headless Vulkan on Mesa wants a runtime directory even without a window system.
if [[ -z ${XDG_RUNTIME_DIR:-} ]]; then
  export XDG_RUNTIME_DIR=$work/xdg
  mkdir -p "$XDG_RUNTIME_DIR"
  chmod 700 "$XDG_RUNTIME_DIR"
fi

golden_check() { # golden_check DESCRIPTOR MODE [more -D arguments]
  local descriptor=$1 mode=$2
  shift 2
  cmake -DVKPHONG_EXE="$exe" -DSOURCE_DIR="$root" -DDESCRIPTOR="$descriptor" -DWORK_DIR="$work" \
        -DMODE="$mode" "$@" -P "$root/tests/tools/golden_check.cmake"
}

changed=0 added=0 same=0
for descriptor in "$@"; do
  [[ -f $descriptor ]] || { echo "error: $descriptor: no such descriptor" >&2; exit 2; }
  name=$(basename "$descriptor" .json)
  if grep -q '"compare_with"' "$descriptor"; then
    continue
  fi
  new=$work/$name.png
  golden=$root/tests/golden/$name.png
  golden_check "$descriptor" render -DACTUAL="$new"
  if [[ ! -f $golden ]]; then
    echo "new:     $name ($new)"
    added=$((added + 1))
  elif cmp -s "$new" "$golden"; then
    same=$((same + 1))
    continue
  else
    echo "changed: $name (new image $new; metrics of the new image against the old golden,"
    echo "         with the thresholds CI uses)"
    golden_check "$descriptor" compare -DACTUAL="$new" 2>&1 | sed 's/^/         /'
    changed=$((changed + 1))
  fi
  cp "$new" "$golden"
done
echo "goldens: $changed changed, $added new, $same unchanged; review the heatmaps in $work before committing"
