#!/usr/bin/env bash
# Two jobs that write one file through a linked folder, or through an absolute and a relative
# path, are refused before anything renders: exit 2 and one line naming both jobs.
#   batch_overlap_check.sh VKPHONG WORK_DIR
set -euo pipefail
vkphong=$1 work=$2
rm -rf "$work" && mkdir -p "$work/out/real" && cd "$work"
ln -s real out/linked
fail() { echo "FAIL: $*"; exit 1; }

expect_refused() { # JOB_FILE_TEXT EXPECTED_LINE
    printf '%s\n' "$1" >jobs.json
    set +e
    "$vkphong" batch jobs.json --output-dir out --quiet 2>err.txt
    local code=$?
    set -e
    [[ $code == 2 ]] || fail "exit $code for $1"
    [[ $(cat err.txt) == "$2" ]] || fail "stderr '$(cat err.txt)', expected '$2'"
    [[ -z $(find out -name '*.png') ]] || fail "something was rendered for $1"
}
expect_refused '{"version": 1, "jobs": [{"output": "real/x.png"}, {"output": "linked/x.png"}]}' \
    "error: jobs.json: jobs[1].output: the same as jobs[0]'s"
expect_refused "{\"version\": 1, \"jobs\": [{\"output\": \"y.png\"}, {\"output\": \"$PWD/out/y.png\"}]}" \
    "error: jobs.json: jobs[1].output: the same as jobs[0]'s"
expect_refused '{"version": 1, "jobs": [{"output": "z.png"}, {"output": "real/../z.png"}]}' \
    "error: jobs.json: jobs[1].output: the same as jobs[0]'s"
echo "PASS: outputs that are one file by any spelling are refused"
