#!/usr/bin/env bash
# Names with any byte but NUL keep every output well-formed and unforgeable:
# - a folder diff over files named with a newline (followed by a forged "PASS" line), a control
#   byte and invalid UTF-8: exit 1 (one image differs), the text summary has one line per image
#   that is not a pass and no line a name forged, JUnit XML and the HTML report parse, --json parses;
# - a two-image diff --json on such names, and info --json on an OBJ whose material name is not
#   UTF-8: exit 0 and JSON that parses.
#   odd_names_check.sh VKPHONG WORK_DIR
set -euo pipefail
vkphong=$1 work=$2
rm -rf "$work" && mkdir -p "$work/expected" "$work/actual" && cd "$work"
fail() { echo "FAIL: $*"; exit 1; }

"$vkphong" render --size 16x16 -o a.png >/dev/null
"$vkphong" render --size 16x16 --debug normals -o b.png >/dev/null
names=($'forged\nPASS fake.png' $'control\x01.png' $'latin\xff.png')
for name in "${names[@]}"; do cp a.png "expected/$name"; cp a.png "actual/$name"; done
cp b.png "actual/${names[2]}" # the one that differs

set +e
"$vkphong" diff expected actual --junit results.xml --report report.html >summary.txt
code=$?
"$vkphong" diff expected actual --json >summary.json
json_code=$?
set -e
[[ $code == 1 && $json_code == 1 ]] || fail "folder diff exit codes $code and $json_code, expected 1"
grep -q '^FAIL latin\\xFF.png: ' summary.txt || fail "no escaped FAIL line: $(cat summary.txt)"
! grep -q '^PASS fake' summary.txt || fail "a file name forged a line: $(cat summary.txt)"
[[ $(wc -l <summary.txt) == 3 ]] || fail "summary is not 3 lines: $(cat summary.txt)"
python3 - <<'PY' || fail "a report does not parse"
import json, xml.etree.ElementTree as ET
suite = ET.parse("results.xml").getroot()
cases = suite.iter("testcase")
names = sorted(c.get("name") for c in cases)
assert names == ["control\\x01.png", "forged\\nPASS fake.png", "latin\\xFF.png"], names
open("report.html", encoding="utf-8").read()  # valid UTF-8
summary = json.load(open("summary.json", encoding="utf-8"))
assert summary["summary"]["failed"] == 1, summary["summary"]
PY

"$vkphong" diff "expected/${names[2]}" "actual/${names[0]}" --json >pair.json || fail "pair diff --json failed"
python3 -c 'import json; json.load(open("pair.json", encoding="utf-8"))' || fail "pair diff --json does not parse"

mkdir obj
printf 'newmtl \xffname\nKd 1 0 0\n' >obj/m.mtl
printf 'mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl \xffname\nf 1 2 3\n' >obj/m.obj
"$vkphong" info obj/m.obj --json >info.json || fail "info --json on a non-UTF-8 material name failed"
python3 -c 'import json; d = json.load(open("info.json", encoding="utf-8")); assert d["materials"][0]["name"] == "\ufffdname", d["materials"]' ||
    fail "info --json does not parse or lost the name"
"$vkphong" info obj/m.obj | grep -q '"\\xFFname"' || fail "info does not print the name escaped"
echo "PASS: odd names give well-formed, unforgeable outputs"
