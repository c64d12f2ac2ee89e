#!/bin/sh
# Soak runs, by hand: long sequences and a long viewer session must keep memory flat.
# Each run prints one line (peak memory after frame 100 and at the end, the growth, RSS) and fails
# when the peak grew by 5 MiB or more, or the validation layer said anything. The suite runs short
# versions of the same checks (tests/cmake/soak.cmake). Figures: BENCHMARKS.md.
#
#   tools/soak.sh [BUILD] [headless|helmet|viewer]...   (default: build, all three)
#
# SOAK_FRAMES (10000), SOAK_HELMET_FRAMES (2000) and SOAK_VIEW_SECONDS (300) change the lengths.
# The helmet run needs the test corpus (VKPHONG_CORPUS_DIR or ../shared/corpus); the viewer xvfb-run.
set -eu
repo=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-build}
[ $# -gt 0 ] && shift
runs=${*:-headless helmet viewer}
case $build in /*) ;; *) build=$repo/$build ;; esac
vkphong=$build/vkphong
corpus=${VKPHONG_CORPUS_DIR:-$repo/../shared/corpus}
: "${XDG_RUNTIME_DIR:=/tmp/vkphong-runtime-$(id -u)}"
export XDG_RUNTIME_DIR
mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
work=$(mktemp -d /tmp/vkphong-soak.XXXXXX)
trap 'rm -rf "$work"' EXIT

check() { # NAME EXPECTED_CODE EXPECTED_OUTPUT COMMAND...
    name=$1 code=$2 output=$3
    shift 3
    cmake -DNAME="$name" -DEXPECT_CODE="$code" -DEXPECT_OUTPUT="$output" -DWORK_DIR="$work" \
        -DLIMIT_KIB="$limit" -P "$repo/tests/tools/memory_growth.cmake" -- "$@"
    rm -f "$work"/*.png
}

for run in $runs; do
    start=$(date +%s) limit=5120
    case $run in
    headless)
        check "headless 64x64" 0 "" "$vkphong" render --validation --size 64x64 --frames "${SOAK_FRAMES:-10000}" \
            -o "$work/f_%05d.png" ;;
    helmet)
        check "helmet 640x360" 0 "" "$vkphong" render --validation --size 640x360 \
            --frames "${SOAK_HELMET_FRAMES:-2000}" -o "$work/h_%05d.png" \
            "$corpus/valid/gdlynx_DamagedHelmet_gltf/DamagedHelmet.gltf" ;;
    viewer)
        # Until SIGTERM (timeout runs inside xvfb-run, so the signal reaches vkphong, which exits
        # 143): every 10 frames the next of resize, minimise, R, Ctrl+R and a screenshot. Twice:
        # without the validation layer for the memory limit, then with it for silence; the layer's
        # own bookkeeping grows with every reload (BENCHMARKS.md), so that run reports its growth.
        for validation in "" --validation; do
            [ -n "$validation" ] && limit=none
            check "viewer ${SOAK_VIEW_SECONDS:-300} s ${validation:-without validation}" 143 \
                "stopped by SIGTERM;shaders reloaded;wrote vkphong-screenshot" \
                xvfb-run -a timeout --preserve-status -s TERM "${SOAK_VIEW_SECONDS:-300}" "$vkphong" view \
                $validation --size 320x180 --cycle-every 10 --shader-dir "$repo/shaders_glsl"
        done ;;
    *)
        echo "soak.sh: unknown run '$run' (headless, helmet, viewer)" >&2
        exit 2 ;;
    esac
    echo "  ($(($(date +%s) - start)) s)"
done
