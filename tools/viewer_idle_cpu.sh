#!/bin/sh
# CPU time of a viewer that nobody touches: `vkphong view --time 1` (time frozen) under Xvfb, left
# alone for WARMUP seconds to start, then measured for SECONDS from /proc/PID/stat (user + sys of
# every thread of the viewer's process), then stopped with SIGTERM. Prints one line: the CPU
# seconds and their share of one core. Figures: BENCHMARKS.md (the viewer at rest).
#
#   tools/viewer_idle_cpu.sh [BUILD] [SECONDS] [VIEW_ARGS...]   (default: build, 10 s, no arguments)
#
# WARMUP (5) changes the start-up allowance. Exits 1 when the viewer did not exit 143 on SIGTERM.
set -eu
repo=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-build}
seconds=${2:-10}
[ $# -gt 0 ] && shift
[ $# -gt 0 ] && shift
case $build in /*) ;; *) build=$repo/$build ;; esac
: "${XDG_RUNTIME_DIR:=/tmp/vkphong-runtime-$(id -u)}"
export XDG_RUNTIME_DIR
mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
work=$(mktemp -d /tmp/vkphong-idle.XXXXXX)
trap 'rm -rf "$work"' EXIT

# The shell writes its PID and then becomes the viewer (exec), so the PID is the viewer's.
xvfb-run -a sh -c 'echo $$ > "$0/pid"; exec "$@"' "$work" "$build/vkphong" view --time 1 "$@" \
    >"$work/out" 2>&1 &
runner=$!
sleep "${WARMUP:-5}"
pid=$(cat "$work/pid")
ticks() { # user + sys clock ticks of $pid: fields 14 and 15, counted after the ") " that ends the name
    sed 's/.*) //' "/proc/$pid/stat" | awk '{ print $12 + $13 }'
}
before=$(ticks)
sleep "$seconds"
after=$(ticks)
kill -TERM "$pid"
code=0
wait "$runner" || code=$?
hz=$(getconf CLK_TCK)
awk -v t=$((after - before)) -v hz="$hz" -v s="$seconds" \
    'BEGIN { printf "viewer at rest: %.2f CPU s in %s s, %.1f %% of one core\n", t / hz, s, 100 * t / hz / s }'
if [ "$code" -ne 143 ]; then
    echo "the viewer exited $code on SIGTERM, not 143:" >&2
    cat "$work/out" >&2
    exit 1
fi
