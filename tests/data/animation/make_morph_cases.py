#!/usr/bin/env python3
"""Writes the morph target test models (tests/unit/scene/test_morph_targets.cpp,
tests/unit/app/test_animation_render.cpp). Each is the 0.2 x 0.2 quad of make_animation_cases.py
(corners (+-0.1, +-0.1, 0), facing +Z) with targets that keep it a rectangle, so its pixel
centroid is worked out by hand: target "right" moves the two right corners by (0.8, 0, 0),
target "top" the two top corners by (0, 0.8, 0). With weights (a, b) the quad spans
x in [-0.1, 0.1 + 0.8 a], y in [-0.1, 0.1 + 0.8 b]: its centre is (0.4 a, 0.4 b, 0).

- morph_half.gltf: target "right" only, mesh.weights [0.5], no animation: centre (0.2, 0, 0).
- morph_sparse.gltf: the same target as a sparse accessor without a bufferView (zeros with the
  two right corners substituted), mesh.weights [1] overridden by node.weights [0.25]: centre
  (0.1, 0, 0).
- morph_weights.gltf: both targets, mesh.weights [0, 1] (the rest: centre (0, 0.4, 0)) and three
  weights animations: "linear" keys 0 s [0, 0] and 2 s [1, 0.5] (at 1 s (0.5, 0.25): centre
  (0.2, 0.1, 0)); "step" keys 0, 1, 2 s [0, 0], [1, 1], [1, 1] (jumps to centre (0.4, 0.4, 0) at
  1 s); "cubic" CUBICSPLINE keys 0 s [0, 0] and 2 s [1, 1] with zero tangents (at 1 s the Hermite
  value is 0.5: centre (0.2, 0.2, 0)).
- morph_256_targets.gltf: 256 targets naming one accessor (target "right"), all weights 0:
  12,288 bytes of deltas from a 156-byte buffer in a file of about 5 KB, for the loader's byte
  limit.

`make_morph_cases.py --bench-grid FILE` writes, instead, the benchmark model of BENCHMARKS.md
("Morph targets"), not committed (a .gltf and its 4.8 MB .bin): a 224 x 224 grid of 50,176
vertices with NORMAL and two POSITION + NORMAL targets (a bulge and a ripple), their weights
animated LINEAR over 2 s.

Standard library only. Run once; the outputs are committed. The output is deterministic."""
import json
import math
import struct
import sys
from pathlib import Path

from make_animation_cases import ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER, FLOAT, HERE, USHORT, Doc, floats

RIGHT = [(0, 0, 0), (0.8, 0, 0), (0.8, 0, 0), (0, 0, 0)]  # per corner, in quad_mesh's order
TOP = [(0, 0, 0), (0, 0, 0), (0, 0.8, 0), (0, 0.8, 0)]


def delta(doc, corners):
    return doc.accessor(floats(*[c for p in corners for c in p]), FLOAT, "VEC3", 4, ARRAY_BUFFER,
                        min=[min(p[i] for p in corners) for i in range(3)],
                        max=[max(p[i] for p in corners) for i in range(3)])


def morphed_quad(name, targets, weights):
    """The quad with POSITION targets (per-corner deltas, or None for a sparse one made after)."""
    doc = Doc(name)
    doc.json["nodes"].append({"mesh": doc.quad_mesh()})
    mesh = doc.json["meshes"][0]
    mesh["primitives"][0]["targets"] = [{"POSITION": delta(doc, t)} for t in targets]
    mesh["weights"] = weights
    return doc


def sparse_right(doc):
    """Target "right" as an accessor without a bufferView: zeros, the right corners substituted."""
    doc.accessor(struct.pack("<2H", 1, 2), USHORT, "SCALAR", 2)
    doc.accessor(floats(0.8, 0, 0, 0.8, 0, 0), FLOAT, "VEC3", 2)
    index_view, value_view = len(doc.json["bufferViews"]) - 2, len(doc.json["bufferViews"]) - 1
    del doc.json["accessors"][-2:]  # only their bufferViews are used
    doc.json["accessors"].append({
        "componentType": FLOAT, "type": "VEC3", "count": 4, "min": [0, 0, 0], "max": [0.8, 0, 0],
        "sparse": {"count": 2, "indices": {"bufferView": index_view, "componentType": USHORT},
                   "values": {"bufferView": value_view}},
    })
    return len(doc.json["accessors"]) - 1


def weights_animation(doc, name, interpolation, times, values):
    inp = doc.accessor(floats(*times), FLOAT, "SCALAR", len(times), min=[times[0]], max=[times[-1]])
    out = doc.accessor(floats(*values), FLOAT, "SCALAR", len(values))
    doc.json["animations"].append({
        "name": name,
        "samplers": [{"input": inp, "output": out, "interpolation": interpolation}],
        "channels": [{"sampler": 0, "target": {"node": 0, "path": "weights"}}],
    })


def main():
    morphed_quad("morph_half.gltf", [RIGHT], [0.5]).write()

    doc = morphed_quad("morph_sparse.gltf", [], [1])
    doc.json["meshes"][0]["primitives"][0]["targets"] = [{"POSITION": sparse_right(doc)}]
    doc.json["nodes"][0]["weights"] = [0.25]
    doc.write()

    doc = morphed_quad("morph_weights.gltf", [RIGHT, TOP], [0, 1])
    doc.json["meshes"][0]["extras"] = {"targetNames": ["right", "top"]}
    weights_animation(doc, "linear", "LINEAR", [0, 2], [0, 0, 1, 0.5])
    weights_animation(doc, "step", "STEP", [0, 1, 2], [0, 0, 1, 1, 1, 1])
    # Per key: in-tangents (2), values (2), out-tangents (2).
    weights_animation(doc, "cubic", "CUBICSPLINE", [0, 2], [0, 0, 0, 0, 0, 0,
                                                           0, 0, 1, 1, 0, 0])
    doc.write()

    doc = morphed_quad("morph_256_targets.gltf", [RIGHT], [0] * 256)
    doc.json["meshes"][0]["primitives"][0]["targets"] *= 256
    doc.write()
    # Compact, so that the file stays well under its deltas' size.
    (HERE / doc.name).write_text(json.dumps(json.loads((HERE / doc.name).read_text()), separators=(",", ":")) + "\n")


def bench_grid(path):
    side = 224
    doc = Doc(Path(path).name)
    grid = [((i % side) / (side - 1) - 0.5, (i // side) / (side - 1) - 0.5) for i in range(side * side)]
    pos = doc.accessor(floats(*[c for x, y in grid for c in (x, y, 0)]), FLOAT, "VEC3", len(grid), ARRAY_BUFFER,
                       min=[-0.5, -0.5, 0], max=[0.5, 0.5, 0])
    nrm = doc.accessor(floats(*[0, 0, 1] * len(grid)), FLOAT, "VEC3", len(grid), ARRAY_BUFFER)
    quads = [(y * side + x) for y in range(side - 1) for x in range(side - 1)]
    idx = doc.accessor(struct.pack("<%dI" % (6 * len(quads)), *[
        v for q in quads for v in (q, q + 1, q + side + 1, q, q + side + 1, q + side)]), 5125, "SCALAR",
        6 * len(quads), ELEMENT_ARRAY_BUFFER)
    targets = []
    for shape in (lambda x, y: 0.3 * math.exp(-8 * (x * x + y * y)), lambda x, y: 0.05 * math.sin(20 * x)):
        heights = [shape(x, y) for x, y in grid]
        dz = doc.accessor(floats(*[c for h in heights for c in (0, 0, h)]), FLOAT, "VEC3", len(grid), ARRAY_BUFFER,
                          min=[0, 0, min(heights)], max=[0, 0, max(heights)])
        tilt = doc.accessor(floats(*[c for x, y in grid for c in (-x * 0.5, -y * 0.5, 0)]), FLOAT, "VEC3",
                            len(grid), ARRAY_BUFFER)
        targets.append({"POSITION": dz, "NORMAL": tilt})
    doc.json["meshes"].append({"primitives": [{"attributes": {"POSITION": pos, "NORMAL": nrm}, "indices": idx,
                                               "material": 0, "targets": targets}]})
    doc.json["nodes"].append({"mesh": 0})
    weights_animation(doc, "breathe", "LINEAR", [0, 1, 2], [0, 0, 1, 1, 0, 0])
    doc.json["buffers"][0] = {"byteLength": len(doc.bin), "uri": Path(path).with_suffix(".bin").name}
    Path(path).with_suffix(".bin").write_bytes(bytes(doc.bin))
    Path(path).write_text(json.dumps(doc.json) + "\n")


if __name__ == "__main__":
    if sys.argv[1:2] == ["--bench-grid"]:
        bench_grid(sys.argv[2])
    else:
        main()
