#!/usr/bin/env bash
# A 1x1 PNG whose IDAT inflates to 500 MB: `diff` decodes only the pixels the header asks for and
# peaks far below what inflating the whole stream would take (510 MB with stb_image). The file is
# made here.
#   png_bomb_check.sh VKPHONG WORK_DIR
set -euo pipefail
vkphong=$1 work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work"
python3 - <<'PY'
import struct, zlib
def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
deflate = zlib.compressobj(9)
idat = [deflate.compress(b"\0\0\0\0\xff")] + [deflate.compress(bytes(1 << 20)) for _ in range(500)] + [deflate.flush()]
with open("bomb.png", "wb") as f:
    f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 1, 1, 8, 6, 0, 0, 0))
            + chunk(b"IDAT", b"".join(idat)) + chunk(b"IEND", b""))
PY
/usr/bin/time -o time.txt -f '%M' "$vkphong" diff bomb.png bomb.png >out.txt || { echo "FAIL: diff failed"; exit 1; }
peak_kib=$(tail -1 time.txt)
grep -qx PASS out.txt || { echo "FAIL: $(cat out.txt)"; exit 1; }
# 9 MiB in Release, 124 MiB under ASan (its shadow memory and allocator); inflating the whole stream
# would hold 500 MB more.
((peak_kib < 200 * 1024)) || { echo "FAIL: peak ${peak_kib} KiB, over 200 MiB"; exit 1; }
echo "PASS: a 1x1 PNG inflating to 500 MB peaks at $((peak_kib / 1024)) MiB"
