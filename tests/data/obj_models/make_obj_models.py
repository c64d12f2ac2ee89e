#!/usr/bin/env python3
"""Writes the OBJ test models and the same geometry as glTF, next to this script.

Run once; the outputs are committed, so CI needs neither this script nor Python. Standard library
only (PNGs through zlib). The output is deterministic: running it again rewrites the same bytes.

panel.obj / panel.mtl / panel.gltf, in the XY plane facing +Z:
  left quad   material "textured" (map_Kd, map_Ks, map_Bump -bm 0.8), one quad face with vn
  right quad  the same material with its U mirrored (the tangent frame flips), no vn, `s 1`
  pentagon    material "glass" (Kd, Ks, Ns, Tr 0.4: blended, no maps), one 5-corner face, `s off`,
              in front of the seam
panel.gltf holds the same triangles, UVs with the OBJ v flipped (1 - v), the normals the OBJ
loader computes (+Z) and KHR_materials_specular materials with the same Kd, Ks and maps.
panel_uv_unflipped.obj writes every v as 1 - v: rendered, it must differ (the UV flip matters).
bad_index.obj, missing_map.obj/.mtl: an error and a warning for the command-line tests.
*.fuzz: the two OBJ files with their MTL in one input, the seeds of the obj fuzz target.
"""
import base64
import json
import math
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
SIZE = 64  # texture edge in pixels
CELL = 16  # one normal-map stud per 16x16 cell


def write(name, data):
    path = os.path.join(HERE, name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data.encode() if isinstance(data, str) else data)


def png(pixels):
    """RGB PNG of SIZE x SIZE from a function (x, y) -> (r, g, b), y = row from the top."""
    raw = b"".join(b"\0" + bytes(c for x in range(SIZE) for c in pixels(x, y)) for y in range(SIZE))

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))

    header = struct.pack(">IIBBBBB", SIZE, SIZE, 8, 2, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")


def diffuse(x, y):
    # Four quadrants of different colours: any flip of u or v swaps them. Dark lines on the stud grid.
    if x % CELL == 0 or y % CELL == 0:
        return (40, 40, 40)
    top, left = y < SIZE // 2, x < SIZE // 2
    return {(True, True): (200, 60, 50), (True, False): (60, 170, 70),
            (False, True): (60, 90, 200), (False, False): (220, 200, 60)}[(top, left)]


def specular(x, y):
    # Shiny only in the top-left quadrant.
    v = 255 if (x < SIZE // 2 and y < SIZE // 2) else 50
    return (v, v, v)


def normal(x, y):
    # A raised pyramid per cell; green is +Y toward the top of the image (glTF's convention).
    cx = (x % CELL + 0.5) / CELL * 2 - 1
    cy = -((y % CELL + 0.5) / CELL * 2 - 1)
    s, c = math.sin(math.radians(30)), math.cos(math.radians(30))
    n = (math.copysign(s, cx), 0.0, c) if abs(cx) > abs(cy) else (0.0, math.copysign(s, cy), c)
    return tuple(int(round((v * 0.5 + 0.5) * 255)) for v in n)


# --- geometry ----------------------------------------------------------------------------------
LEFT = [(-2, -1, 0), (0, -1, 0), (0, 1, 0), (-2, 1, 0)]
RIGHT = [(0, -1, 0), (2, -1, 0), (2, 1, 0), (0, 1, 0)]
OBJ_UV_LEFT = [(0, 0), (1, 0), (1, 1), (0, 1)]  # OBJ v runs up
OBJ_UV_RIGHT = [(1, 0), (0, 0), (0, 1), (1, 1)]  # mirrored in u: meets the left quad at u = 1
PENTAGON = [(round(0.7 * math.cos(math.radians(90 + 72 * k)), 6), round(-0.2 + 0.7 * math.sin(math.radians(90 + 72 * k)), 6), 0.3)
            for k in range(5)]


def num(v):
    return ("%.6f" % v).rstrip("0").rstrip(".") if v != int(v) else str(int(v))


def obj_text(flip_v):
    lines = ["# made by make_obj_models.py", "mtllib panel.mtl", "o panel"]
    lines += ["v %s %s %s" % tuple(num(c) for c in p) for p in LEFT + RIGHT]
    for u, v in OBJ_UV_LEFT + OBJ_UV_RIGHT:
        lines.append("vt %s %s" % (num(u), num(1 - v if flip_v else v)))
    lines += ["vn 0 0 1", "usemtl textured", "f 1/1/1 2/2/1 3/3/1 4/4/1", "s 1", "f 5/5 6/6 7/7 8/8"]
    lines += ["o pentagon"] + ["v %s %s %s" % tuple(num(c) for c in p) for p in PENTAGON]
    lines += ["usemtl glass", "s off", "f -5 -4 -3 -2 -1", ""]
    return "\n".join(lines)


MTL = """# made by make_obj_models.py
newmtl textured
Kd 0.9 0.9 0.9
Ks 0.8 0.8 0.8
Ns 64
map_Kd textures/diffuse.png
map_Ks textures\\specular.png
map_Bump -bm 0.8 textures/normal.png

newmtl glass
Kd 0.9 0.5 0.1
Ks 0.5 0.5 0.5
Ns 16
Tr 0.4
"""


def gltf_document():
    """The same triangles (fans of the OBJ faces) with the loader's UVs and normals."""
    positions, normals, uvs, indices = [], [], [], []
    prims = []
    for quads, material in (([(LEFT, OBJ_UV_LEFT), (RIGHT, OBJ_UV_RIGHT)], 0), ([(PENTAGON, None)], 1)):
        start = len(indices)
        for corners, uv in quads:
            base = len(positions)
            positions += corners
            normals += [(0, 0, 1)] * len(corners)
            uvs += [(u, 1 - v) for u, v in uv] if uv else [(0, 0)] * len(corners)
            for k in range(1, len(corners) - 1):
                indices += [base, base + k, base + k + 1]
        prims.append((start, len(indices) - start, material))
    blob = b"".join(struct.pack("<3f", *p) for p in positions)
    blob += b"".join(struct.pack("<3f", *n) for n in normals)
    blob += b"".join(struct.pack("<2f", *t) for t in uvs)
    index_offset = len(blob)
    blob += b"".join(struct.pack("<I", i) for i in indices)
    n = len(positions)
    views = [{"buffer": 0, "byteOffset": 0, "byteLength": 12 * n},
             {"buffer": 0, "byteOffset": 12 * n, "byteLength": 12 * n},
             {"buffer": 0, "byteOffset": 24 * n, "byteLength": 8 * n},
             {"buffer": 0, "byteOffset": index_offset, "byteLength": 4 * len(indices)}]
    lo = [min(p[i] for p in positions) for i in range(3)]
    hi = [max(p[i] for p in positions) for i in range(3)]
    accessors = [{"bufferView": 0, "componentType": 5126, "count": n, "type": "VEC3", "min": lo, "max": hi},
                 {"bufferView": 1, "componentType": 5126, "count": n, "type": "VEC3"},
                 {"bufferView": 2, "componentType": 5126, "count": n, "type": "VEC2"}]
    primitives = []
    for start, count, material in prims:
        accessors.append({"bufferView": 3, "byteOffset": 4 * start, "componentType": 5125, "count": count,
                          "type": "SCALAR"})
        primitives.append({"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                           "indices": len(accessors) - 1, "material": material})
    return {
        "asset": {"version": "2.0", "generator": "make_obj_models.py"},
        "extensionsUsed": ["KHR_materials_specular"],
        "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"name": "panel", "primitives": primitives}],
        "materials": [
            {"name": "textured",
             "pbrMetallicRoughness": {"baseColorFactor": [0.9, 0.9, 0.9, 1], "baseColorTexture": {"index": 0}},
             "normalTexture": {"index": 2, "scale": 0.8},
             "extensions": {"KHR_materials_specular": {"specularColorFactor": [0.8, 0.8, 0.8],
                                                       "specularColorTexture": {"index": 1}}}},
            {"name": "glass", "alphaMode": "BLEND",
             "pbrMetallicRoughness": {"baseColorFactor": [0.9, 0.5, 0.1, 0.6]},
             "extensions": {"KHR_materials_specular": {"specularColorFactor": [0.5, 0.5, 0.5]}}}],
        "textures": [{"source": 0}, {"source": 1}, {"source": 2}],
        "images": [{"uri": "textures/diffuse.png"}, {"uri": "textures/specular.png"},
                   {"uri": "textures/normal.png"}],
        "buffers": [{"byteLength": len(blob),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}],
        "bufferViews": views,
        "accessors": accessors,
    }


def main():
    write("textures/diffuse.png", png(diffuse))
    write("textures/specular.png", png(specular))
    write("textures/normal.png", png(normal))
    write("panel.obj", obj_text(flip_v=False))
    write("panel_uv_unflipped.obj", obj_text(flip_v=True))
    write("panel.mtl", MTL)
    write("panel.gltf", json.dumps(gltf_document(), indent=1) + "\n")
    # For the command-line tests (tests/cmake/obj.cmake): a face past the last vertex, and a map
    # that does not exist.
    write("bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n")
    write("missing_map.obj", "mtllib missing_map.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                             "usemtl m\nf 1/1 2/2 3/3\n")
    write("missing_map.mtl", "newmtl m\nmap_Kd textures/nowhere.png\n")
    # Seeds of the obj fuzz target (fuzz/fuzz_obj.cpp): the OBJ, a "#---mtl---" line, the MTL.
    for name, flip_v in (("panel", False), ("panel_uv_unflipped", True)):
        obj = obj_text(flip_v).replace("mtllib panel.mtl", "mtllib input.mtl")
        write(name + ".fuzz", obj + "#---mtl---\n" + MTL)


if __name__ == "__main__":
    main()
