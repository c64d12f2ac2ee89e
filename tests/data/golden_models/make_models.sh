#!/usr/bin/env bash
# Writes the hand-made glTF models the golden suite renders (tests/scenes/*.json), next to this
# script. Run once; the outputs are committed, so CI needs neither this script nor its tools.
# It is bash on purpose (the project keeps test tooling to bash and CMake): PNGs are assembled
# byte by byte, gzip supplying the deflate stream and the CRC-32s, so no image library is needed.
# The output is deterministic: running it again rewrites the same bytes.
#
# Every model is built from one 2x2 quad in the XY plane facing +Z (quads.bin), placed by nodes:
#   normal_quad*.gltf     quadrant texture + pyramid-stud normal map, TANGENT supplied; the
#                         variants break one thing each for the negative tests (green-flipped
#                         normal map, tangent.w = -1, no baseColorTexture)
#   alpha_modes.gltf      an opaque back wall, a MASK quad (discs) and a BLEND quad (alpha 0.5)
#   double_sided.gltf     a double-sided quad and a single-sided one, to be seen from behind
#   mr_normal_quad*.gltf  normal_quad with a metallic-roughness map: on the normal map's uv set
#                         (the renderer packs the two into one image) and on TEXCOORD_1, the
#                         same coordinates (kept apart): the two must render alike
set -euo pipefail
cd "$(dirname "$0")"

# --- binary helpers --------------------------------------------------------------------------
# Little-endian float32 bits of the few values the geometry uses (bash has no float arithmetic).
f32() {
  case "$1" in
    0) echo 00000000 ;; 1) echo 0000803f ;; -1) echo 000080bf ;;
    *) echo "make_models.sh: no float32 bits for $1" >&2; exit 1 ;;
  esac
}
floats() { local v; for v in "$@"; do f32 "$v"; done | tr -d '\n'; }
u16() { local v; for v in "$@"; do printf '%02x%02x' $((v & 255)) $((v >> 8)); done; }
be32() { printf '%08x' "$1"; }

# PNG chunk: big-endian length, type, data, CRC-32 of type+data. gzip's trailer holds the CRC-32
# of its input, little-endian, in the last 8 bytes.
chunk() { # chunk TYPE DATA_FILE
  local type_hex crc
  type_hex=$(printf '%s' "$1" | xxd -p)
  be32 "$(stat -c %s "$2")" | xxd -r -p
  printf '%s' "$type_hex" | xxd -r -p
  cat "$2"
  crc=$( { printf '%s' "$type_hex" | xxd -r -p; cat "$2"; } | gzip -n -c | tail -c 8 | head -c 4 | xxd -p)
  printf '%s' "${crc:6:2}${crc:4:2}${crc:2:2}${crc:0:2}" | xxd -r -p
}

# write_png OUT WIDTH HEIGHT COLOUR_TYPE(2 RGB, 6 RGBA) PIXEL_HEX_FILE (rows of pixels, no filter
# bytes). The IDAT is a zlib stream: header, gzip's raw deflate body, Adler-32 of the raw data.
write_png() {
  local out=$1 width=$2 height=$3 colour=$4 pixels=$5 tmp a=1 b=0 byte
  tmp=$(mktemp -d)
  local row_chars=$((width * (colour == 6 ? 4 : 3) * 2))
  fold -w "$row_chars" "$pixels" | sed 's/^/00/' | xxd -r -p > "$tmp/raw"
  for byte in $(od -An -v -tu1 "$tmp/raw"); do
    a=$(((a + byte) % 65521)); b=$(((b + a) % 65521))
  done
  { printf '7801' | xxd -r -p; gzip -n -9 -c "$tmp/raw" | tail -c +11 | head -c -8
    be32 $(((b << 16) | a)) | xxd -r -p; } > "$tmp/idat"
  { be32 "$width"; be32 "$height"; printf '%02x%02x000000' 8 "$colour"; } | xxd -r -p > "$tmp/ihdr"
  : > "$tmp/iend"
  { printf '89504e470d0a1a0a' | xxd -r -p
    chunk IHDR "$tmp/ihdr"; chunk IDAT "$tmp/idat"; chunk IEND "$tmp/iend"; } > "$out"
  rm -r "$tmp"
}

# --- textures (64x64) ------------------------------------------------------------------------
SIZE=64
# Four colours, one per quadrant, with a dark border: shows UV orientation and mirroring.
quadrants() {
  local x y
  for ((y = 0; y < SIZE; y++)); do
    for ((x = 0; x < SIZE; x++)); do
      if ((x < 2 || y < 2 || x >= SIZE - 2 || y >= SIZE - 2)); then printf '202020'
      elif ((y < SIZE / 2)); then ((x < SIZE / 2)) && printf 'd03020' || printf '30b040'
      else ((x < SIZE / 2)) && printf '3050d0' || printf 'e0c030'
      fi
    done
  done
}
# 4x4 raised square pyramids, tangent space (+X image right, +Y image up, as glTF says): each
# facet tilts 30 degrees toward its side, n = (+-0.5, 0, 0.866) or (0, +-0.5, 0.866), stored as
# n * 127.5 + 127.5. GREEN_UP=0 inverts green, the classic DirectX/OpenGL mix-up.
studs() {
  local green_up=$1 x y dx dy up=bf down=40
  ((green_up)) || { up=40; down=bf; }
  for ((y = 0; y < SIZE; y++)); do
    for ((x = 0; x < SIZE; x++)); do
      dx=$((2 * (x % 16) - 15)); dy=$((2 * (y % 16) - 15)) # tile-local, doubled to stay integer
      if ((dx * dx > dy * dy)); then ((dx > 0)) && printf 'bf80ee' || printf '4080ee'
      else ((dy < 0)) && printf '80%see' "$up" || printf '80%see' "$down" # dy < 0: image-up facet
      fi
    done
  done
}
# Metallic-roughness map: roughness (green) 0.19 on the left half, 0.75 on the right; metallic
# (blue) 0 on the top half, 1 on the bottom.
bands() {
  local x y
  for ((y = 0; y < SIZE; y++)); do
    for ((x = 0; x < SIZE; x++)); do
      printf 'ff%s%s' "$( ((x < SIZE / 2)) && echo 30 || echo c0)" "$( ((y < SIZE / 2)) && echo 00 || echo ff)"
    done
  done
}
# Orange discs on a transparent background, 4x4, for alphaMode MASK.
discs() {
  local x y dx dy
  for ((y = 0; y < SIZE; y++)); do
    for ((x = 0; x < SIZE; x++)); do
      dx=$((2 * (x % 16) - 15)); dy=$((2 * (y % 16) - 15))
      ((dx * dx + dy * dy <= 144)) && printf 'f09020ff' || printf 'f0902000'
    done
  done
}

tmp=$(mktemp -d)
trap 'rm -r "$tmp"' EXIT
quadrants > "$tmp/q"; write_png quadrants.png $SIZE $SIZE 2 "$tmp/q"
studs 1 > "$tmp/s"; write_png studs_normal.png $SIZE $SIZE 2 "$tmp/s"
studs 0 > "$tmp/f"; write_png studs_normal_green_down.png $SIZE $SIZE 2 "$tmp/f"
discs > "$tmp/d"; write_png discs.png $SIZE $SIZE 6 "$tmp/d"
bands > "$tmp/b"; write_png metal_rough_bands.png $SIZE $SIZE 2 "$tmp/b"

# --- geometry: quads.bin ---------------------------------------------------------------------
# offset 0 POSITION, 48 NORMAL, 96 TANGENT w=+1, 160 TANGENT w=-1, 224 TEXCOORD_0, 256 indices.
# UV (0,0) is the image's top-left, at the quad's top-left corner, so +u = +X and image-up = +Y:
# the correct tangent is (1,0,0) with w = +1.
{
  floats -1 -1 0  1 -1 0  1 1 0  -1 1 0
  floats 0 0 1  0 0 1  0 0 1  0 0 1
  floats 1 0 0 1  1 0 0 1  1 0 0 1  1 0 0 1
  floats 1 0 0 -1  1 0 0 -1  1 0 0 -1  1 0 0 -1
  floats 0 1  1 1  1 0  0 0
  u16 0 1 2  0 2 3
} | xxd -r -p > quads.bin

# --- glTF files ------------------------------------------------------------------------------
# The buffer, its views and accessors are the same in every file; ACCESSORS is 0 POSITION,
# 1 NORMAL, 2 TANGENT(+1), 3 TANGENT(-1), 4 TEXCOORD_0, 5 indices.
COMMON='"asset": {"version": "2.0", "generator": "vkphong tests/data/golden_models/make_models.sh"},
  "buffers": [{"uri": "quads.bin", "byteLength": 268}],
  "bufferViews": [
    {"buffer": 0, "byteOffset": 0, "byteLength": 256, "target": 34962},
    {"buffer": 0, "byteOffset": 256, "byteLength": 12, "target": 34963}
  ],
  "accessors": [
    {"bufferView": 0, "byteOffset": 0, "componentType": 5126, "count": 4, "type": "VEC3",
     "min": [-1, -1, 0], "max": [1, 1, 0]},
    {"bufferView": 0, "byteOffset": 48, "componentType": 5126, "count": 4, "type": "VEC3"},
    {"bufferView": 0, "byteOffset": 96, "componentType": 5126, "count": 4, "type": "VEC4"},
    {"bufferView": 0, "byteOffset": 160, "componentType": 5126, "count": 4, "type": "VEC4"},
    {"bufferView": 0, "byteOffset": 224, "componentType": 5126, "count": 4, "type": "VEC2"},
    {"bufferView": 1, "byteOffset": 0, "componentType": 5123, "count": 6, "type": "SCALAR"}
  ],
  "samplers": [{"magFilter": 9729, "minFilter": 9987, "wrapS": 10497, "wrapT": 10497}]'

# A primitive with material M; TANGENT_ACCESSOR empty leaves the attribute out. TEXCOORD_1, when
# asked for, repeats TEXCOORD_0.
primitive() { # primitive MATERIAL [TANGENT_ACCESSOR] [WITH_TEXCOORD_1(0|1)]
  local tangent=${2:+, \"TANGENT\": $2} texcoord1=''
  ((${3:-0})) && texcoord1=', "TEXCOORD_1": 4'
  printf '{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 4%s%s}, "indices": 5, "material": %s}' \
    "$tangent" "$texcoord1" "$1"
}

# normal_quad: one quad; arguments pick the normal-map image, the tangent accessor and whether
# the base colour texture is there.
normal_quad() { # normal_quad OUT NORMAL_PNG TANGENT_ACCESSOR WITH_BASE_COLOUR(0|1)
  local base_colour=''
  (($4)) && base_colour='"baseColorTexture": {"index": 0}, '
  cat > "$1" <<JSON
{
  $COMMON,
  "images": [{"uri": "quadrants.png"}, {"uri": "$2"}],
  "textures": [{"sampler": 0, "source": 0}, {"sampler": 0, "source": 1}],
  "materials": [{"pbrMetallicRoughness": {${base_colour}"metallicFactor": 0, "roughnessFactor": 0.35},
                 "normalTexture": {"index": 1}}],
  "meshes": [{"primitives": [$(primitive 0 "$3")]}],
  "nodes": [{"mesh": 0}],
  "scenes": [{"nodes": [0]}],
  "scene": 0
}
JSON
}
normal_quad normal_quad.gltf studs_normal.png 2 1
normal_quad normal_quad_green_down.gltf studs_normal_green_down.png 2 1
normal_quad normal_quad_tangent_w_flipped.gltf studs_normal.png 3 1
normal_quad normal_quad_no_base_colour.gltf studs_normal.png 2 0

# mr_normal_quad: normal_quad's material with a metallic-roughness map read through TEXCOORD_N.
mr_normal_quad() { # mr_normal_quad OUT N
  cat > "$1" <<JSON
{
  $COMMON,
  "images": [{"uri": "quadrants.png"}, {"uri": "studs_normal.png"}, {"uri": "metal_rough_bands.png"}],
  "textures": [{"sampler": 0, "source": 0}, {"sampler": 0, "source": 1}, {"sampler": 0, "source": 2}],
  "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0},
                                          "metallicRoughnessTexture": {"index": 2, "texCoord": $2}},
                 "normalTexture": {"index": 1}}],
  "meshes": [{"primitives": [$(primitive 0 2 1)]}],
  "nodes": [{"mesh": 0}],
  "scenes": [{"nodes": [0]}],
  "scene": 0
}
JSON
}
mr_normal_quad mr_normal_quad.gltf 0
mr_normal_quad mr_normal_quad_texcoord1.gltf 1

cat > alpha_modes.gltf <<JSON
{
  $COMMON,
  "images": [{"uri": "quadrants.png"}, {"uri": "discs.png"}],
  "textures": [{"sampler": 0, "source": 0}, {"sampler": 0, "source": 1}],
  "materials": [
    {"name": "wall", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}, "metallicFactor": 0}},
    {"name": "mask", "alphaMode": "MASK", "alphaCutoff": 0.5,
     "pbrMetallicRoughness": {"baseColorTexture": {"index": 1}, "metallicFactor": 0}},
    {"name": "blend", "alphaMode": "BLEND",
     "pbrMetallicRoughness": {"baseColorFactor": [0.9, 0.9, 1.0, 0.4], "metallicFactor": 0}}
  ],
  "meshes": [{"primitives": [$(primitive 0)]}, {"primitives": [$(primitive 1)]},
             {"primitives": [$(primitive 2)]}],
  "nodes": [
    {"name": "wall", "mesh": 0, "translation": [0, 0, -0.6], "scale": [2.4, 1.3, 1]},
    {"name": "mask", "mesh": 1, "translation": [-1.1, 0, 0]},
    {"name": "blend", "mesh": 2, "translation": [1.1, 0, 0]}
  ],
  "scenes": [{"nodes": [0, 1, 2]}],
  "scene": 0
}
JSON

cat > double_sided.gltf <<JSON
{
  $COMMON,
  "images": [{"uri": "quadrants.png"}],
  "textures": [{"sampler": 0, "source": 0}],
  "materials": [
    {"name": "two sides", "doubleSided": true,
     "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}, "metallicFactor": 0}},
    {"name": "front only", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}, "metallicFactor": 0}}
  ],
  "meshes": [{"primitives": [$(primitive 0)]}, {"primitives": [$(primitive 1)]}],
  "nodes": [
    {"name": "double-sided, left seen from the front", "mesh": 0, "translation": [-1.1, 0, 0]},
    {"name": "single-sided, culled from behind", "mesh": 1, "translation": [1.1, 0, 0]}
  ],
  "scenes": [{"nodes": [0, 1]}],
  "scene": 0
}
JSON
