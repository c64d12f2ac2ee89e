#!/usr/bin/env bash
# Memory that grows with references, not bytes: 40 glTF images naming one 20 MB file (that is not
# an image) are read once, so `info` peaks far below the 800 MB that 40 reads would hold; every
# image still gets its warning. The file is made here (zeros), not kept in the repository.
#   image_refs_memory.sh VKPHONG WORK_DIR
set -euo pipefail
vkphong=$1 work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
head -c 20000000 /dev/zero >big.png
{
    printf '{"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],'
    printf '"meshes":[{"primitives":[{"attributes":{"POSITION":0},"material":0}]}],'
    printf '"accessors":[{"componentType":5126,"type":"VEC3","count":3,"min":[0,0,0],"max":[0,0,0]}],'
    printf '"images":['; for i in $(seq 0 39); do printf '%s{"uri":"big.png"}' "$([[ $i == 0 ]] || echo ,)"; done
    printf '],"textures":['; for i in $(seq 0 39); do printf '%s{"source":%d}' "$([[ $i == 0 ]] || echo ,)" "$i"; done
    printf '],"materials":['
    for i in $(seq 0 39); do printf '%s{"pbrMetallicRoughness":{"baseColorTexture":{"index":%d}}}' "$([[ $i == 0 ]] || echo ,)" "$i"; done
    printf ']}\n'
} >refs.gltf
/usr/bin/time -o time.txt -f '%M' "$vkphong" info refs.gltf >/dev/null 2>warnings.txt || fail "info failed: $(tail -1 warnings.txt)"
peak_kib=$(tail -1 time.txt)
[[ $(grep -c "is not an image" warnings.txt) == 40 ]] || fail "expected 40 warnings: $(head -3 warnings.txt)"
# 29 MiB in Release, 149 MiB under ASan (its shadow memory and allocator); 40 reads hold 800 MB.
((peak_kib < 300 * 1024)) || fail "peak ${peak_kib} KiB, over 300 MiB (one read is 20 MB)"
echo "PASS: 40 references to one 20 MB file peak at $((peak_kib / 1024)) MiB"
