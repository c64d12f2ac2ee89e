#!/usr/bin/env bash
# The folder diff's report copies its failing images through the one output writer: a read-only
# file where a copy goes is refused (exit 2, one line) as at any output, not replaced.
#   report_output_check.sh VKPHONG WORK_DIR
set -euo pipefail
vkphong=$1 work=$2
rm -rf "$work" && mkdir -p "$work/expected" "$work/actual" && cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
"$vkphong" render --size 16x16 -o expected/x.png >/dev/null
"$vkphong" render --size 16x16 --debug normals -o actual/x.png >/dev/null
mkdir -p report_files/0
echo "keep" >report_files/0/expected.png
chmod 444 report_files/0/expected.png
set +e
"$vkphong" diff expected actual --report report.html >/dev/null 2>err.txt
code=$?
set -e
[[ $code == 2 ]] || fail "exit $code, expected 2"
[[ $(cat err.txt) == "error: report_files/0/expected.png: cannot write file (the file is read-only)" ]] ||
    fail "stderr: $(cat err.txt)"
[[ $(cat report_files/0/expected.png) == keep ]] || fail "the read-only file was replaced"
echo "PASS: the report's copies follow the output rules"
