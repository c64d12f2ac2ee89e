#!/usr/bin/env python3
"""Writes the animation test models, each with an answer a test can compute by hand
(tests/unit/scene/test_animation.cpp, tests/unit/app/test_animation_render.cpp):

- translate_linear.gltf: a 0.2 x 0.2 quad facing +Z whose node slides from x = -1 to x = 1 over
  2 s (LINEAR, animation "slide"); a second animation "rise" moves it from y = -1 to y = 1 over
  4 s. The node's rest translation is (0, 0, 0): --animation none shows the quad at the origin.
- translate_step.gltf: STEP keys at 0, 1 and 2 s: (-1, 0, 0), (0, 0.5, 0), (1, 0, 0).
- translate_cubic.gltf: CUBICSPLINE keys at 0 and 2 s, values (-1, 0, 0) and (1, 0, 0), out
  tangent (0, 1, 0) at the first and in tangent (0, -1, 0) at the second: at t = 1 the Hermite
  value is (0, 0.5, 0).
- rotate_170.gltf: a parent node turns about +Z from identity to 170 degrees over 2 s, the second
  key stored as the negated quaternion (the same rotation); its child quad sits at x = 0.8. The
  shortest path puts the quad at 85 degrees at t = 1, at (0.8 cos 85, 0.8 sin 85); the long way
  would put it at -95 degrees.
- nodes_100.gltf: 100 quads in a 10 x 10 grid, each its own node with a LINEAR translation and
  rotation channel (4 keys over 2 s) in one animation: the benchmark of pose evaluation
  (BENCHMARKS.md, "Animation").
- front.json: the scene file the render tests use: a fixed camera at (0, 0, 4) looking at the
  origin, black background, no point light cube.

Standard library only. Run once; the outputs are committed. The output is deterministic."""
import base64
import json
import math
import struct
from pathlib import Path

HERE = Path(__file__).resolve().parent
FLOAT, USHORT = 5126, 5123
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
HALF = 0.1  # half the quad's side


class Doc:
    def __init__(self, name):
        self.name = name
        self.bin = bytearray()
        self.json = {
            "asset": {"version": "2.0", "generator": "tests/data/animation/make_animation_cases.py"},
            "scene": 0,
            "scenes": [{"nodes": [0]}],
            "nodes": [],
            "meshes": [],
            "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 1], "metallicFactor": 0}}],
            "buffers": [{}],
            "bufferViews": [],
            "accessors": [],
            "animations": [],
        }

    def accessor(self, data, component_type, type_, count, target=None, **extra):
        """Appends data (4-byte aligned) as a bufferView and an accessor; returns the accessor."""
        self.bin.extend(b"\0" * (-len(self.bin) % 4))
        view = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if target is not None:
            view["target"] = target
        self.bin.extend(data)
        self.json["bufferViews"].append(view)
        acc = {"bufferView": len(self.json["bufferViews"]) - 1, "componentType": component_type,
               "type": type_, "count": count}
        acc.update(extra)
        self.json["accessors"].append(acc)
        return len(self.json["accessors"]) - 1

    def quad_mesh(self):
        positions = [(-HALF, -HALF, 0), (HALF, -HALF, 0), (HALF, HALF, 0), (-HALF, HALF, 0)]
        pos = self.accessor(floats(*[c for p in positions for c in p]), FLOAT, "VEC3", 4, ARRAY_BUFFER,
                            min=[-HALF, -HALF, 0], max=[HALF, HALF, 0])
        nrm = self.accessor(floats(*[0, 0, 1] * 4), FLOAT, "VEC3", 4, ARRAY_BUFFER)
        idx = self.accessor(struct.pack("<6H", 0, 1, 2, 0, 2, 3), USHORT, "SCALAR", 6, ELEMENT_ARRAY_BUFFER)
        self.json["meshes"].append(
            {"primitives": [{"attributes": {"POSITION": pos, "NORMAL": nrm}, "indices": idx, "material": 0}]})
        return len(self.json["meshes"]) - 1

    def animation(self, name, node, path, interpolation, times, values, components):
        inp = self.accessor(floats(*times), FLOAT, "SCALAR", len(times), min=[times[0]], max=[times[-1]])
        out = self.accessor(floats(*values), FLOAT, "VEC4" if components == 4 else "VEC3",
                            len(values) // components)
        self.json["animations"].append({
            "name": name,
            "samplers": [{"input": inp, "output": out, "interpolation": interpolation}],
            "channels": [{"sampler": 0, "target": {"node": node, "path": path}}],
        })

    def write(self, folder=HERE):
        self.json["buffers"][0] = {
            "byteLength": len(self.bin),
            "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(self.bin)).decode(),
        }
        (folder / self.name).write_text(json.dumps(self.json, indent=1) + "\n")


def floats(*values):
    return struct.pack("<%df" % len(values), *values)


def translated_quad(name, interpolation, times, values, extra=None):
    doc = Doc(name)
    doc.json["nodes"].append({"mesh": doc.quad_mesh(), "translation": [0, 0, 0]})
    doc.animation("slide", 0, "translation", interpolation, times, values, 3)
    if extra:
        extra(doc)
    doc.write()


def main():
    translated_quad("translate_linear.gltf", "LINEAR", [0, 2], [-1, 0, 0, 1, 0, 0],
                    lambda doc: doc.animation("rise", 0, "translation", "LINEAR", [0, 4], [0, -1, 0, 0, 1, 0], 3))
    translated_quad("translate_step.gltf", "STEP", [0, 1, 2], [-1, 0, 0, 0, 0.5, 0, 1, 0, 0])
    # Per key: in-tangent, value, out-tangent.
    translated_quad("translate_cubic.gltf", "CUBICSPLINE", [0, 2],
                    [0, 0, 0, -1, 0, 0, 0, 1, 0,
                     0, -1, 0, 1, 0, 0, 0, 0, 0])

    doc = Doc("rotate_170.gltf")
    doc.json["nodes"].append({"children": [1]})
    doc.json["nodes"].append({"mesh": doc.quad_mesh(), "translation": [0.8, 0, 0]})
    half = math.radians(170) / 2
    doc.animation("turn", 0, "rotation", "LINEAR", [0, 2],
                  [0, 0, 0, 1, 0, 0, -math.sin(half), -math.cos(half)], 4)
    doc.write()

    doc = Doc("nodes_100.gltf")
    mesh = doc.quad_mesh()
    doc.json["scenes"][0]["nodes"] = list(range(100))
    times = doc.accessor(floats(0, 0.5, 1.5, 2), FLOAT, "SCALAR", 4, min=[0], max=[2])
    samplers, channels = [], []
    for i in range(100):
        x, y = (i % 10 - 4.5) * 0.3, (i // 10 - 4.5) * 0.3
        doc.json["nodes"].append({"mesh": mesh, "translation": [x, y, 0]})
        moves = doc.accessor(floats(x, y, 0, x, y + 0.1, 0, x + 0.1, y, 0, x, y, 0), FLOAT, "VEC3", 4)
        turn = [math.radians(i * 3.6 + k * 60) / 2 for k in range(4)]
        turns = doc.accessor(floats(*[c for a in turn for c in (0, 0, math.sin(a), math.cos(a))]), FLOAT, "VEC4", 4)
        for output, path in ((moves, "translation"), (turns, "rotation")):
            channels.append({"sampler": len(samplers), "target": {"node": i, "path": path}})
            samplers.append({"input": times, "output": output, "interpolation": "LINEAR"})
    doc.json["animations"].append({"name": "wave", "samplers": samplers, "channels": channels})
    doc.write()

    scene = {
        "version": 1,
        "background": [0, 0, 0],
        "camera": {"position": [0, 0, 4], "target": [0, 0, 0], "fov_deg": 45, "near": 0.1, "far": 100},
        "light_cubes": False,
    }
    (HERE / "front.json").write_text(json.dumps(scene, indent=1) + "\n")


if __name__ == "__main__":
    main()
