#!/usr/bin/env bash
# A viewer at rest (time frozen, nothing touching it) sleeps in its wait for window events; SIGTERM
# must still close it as Esc does: exit 143 with "error: stopped by SIGTERM", validation clean.
# The signal goes once the viewer has presented the frame that followed a key sent right after its
# first frame (--key-at 0:h), and a second later, when it is waiting.
#   view_signal_check.sh VKPHONG WORK_DIR
set -euo pipefail
vkphong=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
fail() {
    echo "FAIL: $*"
    cat "$work/out" "$work/err"
    [[ -s $work/pid ]] && kill -KILL "$(cat "$work/pid")" 2>/dev/null # no viewer left behind
    exit 1
}

# The shell writes its PID, then becomes the viewer (exec): the PID to signal.
xvfb-run -a sh -c 'echo $$ > "$0/pid"; exec "$@"' "$work" "$vkphong" view --validation --size 160x90 \
    --panel off --time 2 --key-at 0:h >"$work/out" 2>"$work/err" &
runner=$!
for _ in $(seq 600); do # a hang guard, not a timing: the start takes a few seconds
    grep -q "^key h after 0 s: frame" "$work/out" && break
    kill -0 "$runner" 2>/dev/null || fail "the viewer ended before its first frames"
    sleep 0.1
done
grep -q "^key h after 0 s: frame" "$work/out" || fail "the viewer never presented a frame after the key"
sleep 1
kill -TERM "$(cat "$work/pid")"
for _ in $(seq 600); do
    kill -0 "$runner" 2>/dev/null || break
    sleep 0.1
done
kill -0 "$runner" 2>/dev/null && fail "the viewer at rest did not stop on SIGTERM"
code=0
wait "$runner" || code=$?
[[ $code == 143 ]] || fail "exit $code, expected 143"
grep -q "^error: stopped by SIGTERM" "$work/err" || fail "no 'stopped by SIGTERM' line"
grep -qE "[Vv]alidation ([Ee]rror|[Ww]arning):|VUID-" "$work/out" "$work/err" && fail "validation messages"
echo "PASS: the viewer at rest stops on SIGTERM"
