#!/usr/bin/env python3
"""Writes the benchmark stress scene: a rippled, tessellated plane of about one million triangles
(one draw, 32-bit indices, no textures) and a scene file with 16 orbiting point lights.

    tools/make_stress_scene.py OUT_DIR      ->  OUT_DIR/stress.gltf, stress.bin, stress.json

Standard library only, deterministic output."""
import json
import math
import os
import struct
import sys

QUADS = 708  # 708 x 708 quads x 2 = 1,002,528 triangles
SIZE = 6.0   # metres across


def main(out_dir):
    os.makedirs(out_dir, exist_ok=True)
    n = QUADS + 1
    positions, normals = bytearray(), bytearray()
    lo, hi = [1e9] * 3, [-1e9] * 3
    for j in range(n):
        z = (j / QUADS - 0.5) * SIZE
        for i in range(n):
            x = (i / QUADS - 0.5) * SIZE
            # y = 0.05 sin(3x) cos(3z); the normal is (-dy/dx, 1, -dy/dz) normalised.
            y = 0.05 * math.sin(3 * x) * math.cos(3 * z)
            dx = 0.15 * math.cos(3 * x) * math.cos(3 * z)
            dz = -0.15 * math.sin(3 * x) * math.sin(3 * z)
            length = math.sqrt(dx * dx + 1 + dz * dz)
            positions += struct.pack("<3f", x, y, z)
            normals += struct.pack("<3f", -dx / length, 1 / length, -dz / length)
            for axis, value in enumerate((x, y, z)):
                lo[axis], hi[axis] = min(lo[axis], value), max(hi[axis], value)
    indices = bytearray()
    for j in range(QUADS):
        for i in range(QUADS):
            a = j * n + i
            b, c, d = a + 1, a + n, a + n + 1
            indices += struct.pack("<6I", a, c, b, b, c, d)  # counter-clockwise seen from +Y
    blob = positions + normals + indices
    views = [(0, len(positions), 34962), (len(positions), len(normals), 34962),
             (len(positions) + len(normals), len(indices), 34963)]
    gltf = {
        "asset": {"version": "2.0", "generator": "vkphong tools/make_stress_scene.py"},
        "buffers": [{"uri": "stress.bin", "byteLength": len(blob)}],
        "bufferViews": [{"buffer": 0, "byteOffset": o, "byteLength": l, "target": t} for o, l, t in views],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": n * n, "type": "VEC3",
             "min": lo, "max": hi},
            {"bufferView": 1, "componentType": 5126, "count": n * n, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5125, "count": QUADS * QUADS * 6, "type": "SCALAR"},
        ],
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.7, 0.7, 0.75, 1],
                                                "metallicFactor": 0.2, "roughnessFactor": 0.4}}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2,
                                    "material": 0}]}],
        "nodes": [{"mesh": 0}],
        "scenes": [{"nodes": [0]}],
        "scene": 0,
    }
    points = []
    for k in range(16):
        hue = k / 16
        # Sixteen hues, dimmed so that together they do not saturate the surface.
        colour = [0.15 + 0.15 * math.cos(2 * math.pi * (hue + s)) for s in (0, 1 / 3, 2 / 3)]
        points.append({"diffuse": colour, "specular": colour, "ambient": [0.01, 0.01, 0.01],
                       "orbit": {"radius": 0.5 + 0.15 * k, "height": 0.4, "speed": 0.3 + 0.05 * k}})
    scene = {"version": 1, "model": "stress.gltf",
             "camera": {"target": [0, 0, 0], "orbit": {"radius": 4.5, "height": 2.5, "speed": 0.2}},
             "points": points}
    with open(os.path.join(out_dir, "stress.bin"), "wb") as f:
        f.write(blob)
    with open(os.path.join(out_dir, "stress.gltf"), "w") as f:
        json.dump(gltf, f, indent=1)
    with open(os.path.join(out_dir, "stress.json"), "w") as f:
        json.dump(scene, f, indent=1)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "build/stress")
