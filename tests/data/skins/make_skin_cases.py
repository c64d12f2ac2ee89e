#!/usr/bin/env python3
"""Writes the skinning test models, each with an answer a test can compute by hand
(tests/unit/scene/test_skinning.cpp, tests/unit/app/test_skin_render.cpp):

- strip.gltf: a 1 x 0.1 strip along x in the z = 0 plane, facing +Z, in two halves with their own
  vertices: x in [-0.5, 0] (red, COLOR_0, weight 1 on joint 0) and x in [0, 0.5] (green, weight 1 on
  joint 1). Joint 0 is node 1 at (-0.5, 0, 0); joint 1 its child, node 2, at (0.5, 0, 0) local,
  i.e. the world origin. Animation "bend" turns joint 1 about +Z from 0 to 90 degrees over 1 s
  (LINEAR) and holds it there until the clip ends at 2 s: at t = 1 the green half stands on the origin along +y, its centre at (0, 0.25, 0);
  at t = 0.5 (45 degrees) its centre is at (0.25 cos 45, 0.25 sin 45, 0). The skinned mesh node
  (node 0) is translated by (5, 5, 5): the spec says that transform is ignored, so a renderer
  that applies it draws nothing in the test's view. The weights are stored as normalised unsigned
  bytes, the joints as unsigned bytes.
- strip_normal_map.gltf: the same strip, white, with TANGENT (1, 0, 0, 1) and a 1 x 1 normal map
  of tangent-space normal (0.6, 0, 0.8) (the texel (204, 128, 230) decodes to it within 1/255). At
  rest both halves' world normal is (0.6, 0, 0.8); at t = 1 the green half's tangent has turned to
  +y with the bone, so its normal is (0, 0.6, 0.8): the debug normals view shows it as
  (128, 204, 230) instead of (204, 128, 230). A renderer that skins the normal but not the tangent
  keeps (204, 128, 230). Weights are floats, joints unsigned shorts, and JOINTS_1 / WEIGHTS_1 (all
  zero) give it 8 influences.
- strip_morphed.gltf: strip.gltf with each half a primitive of its own (red first, so the green
  half's vertices do not start at the model's vertex 0) and one morph target, at weight 1 from
  mesh.weights: it moves the green half's vertices by +0.1 along x (the red half's deltas are
  zero). Morphing comes before skinning, so the green half spans x in [0.1, 0.6] at rest, centre
  (0.35, 0, 0), and at t = 1 stands along +y with its centre at (0, 0.35, 0); skinning the
  base shape and then adding the delta would put it at (0.1, 0.25, 0).
- bad_*.gltf: strip.gltf broken one way each, for the loader's error lines (test_skinning.cpp).

`make_skin_cases.py --bench-grid FILE [--unskinned]` writes, instead, the benchmark model of
BENCHMARKS.md ("Skinning"), not committed (a .gltf and its .bin): a 224 x 224 grid of 50,176
vertices in the z = 0 plane, facing +Z, skinned to a chain of 64 joints along x (each vertex
weighted between its two nearest joints), every joint but the root swinging 0 -> 4 -> 0 degrees
about +Z over 2 s (LINEAR), so the grid curls. With --unskinned the same grid and the same
animated joint nodes, but no skin: what the same frame costs without skinning.

Standard library only. Run once; the outputs are committed. The output is deterministic."""
import base64
import copy
import json
import math
import struct
import sys
import zlib
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "animation"))
from make_animation_cases import ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER, FLOAT, USHORT, floats  # noqa: E402
from make_animation_cases import Doc as AnimationDoc  # noqa: E402

UBYTE = 5121
HALF_HEIGHT = 0.05


def png_1x1(rgb):
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff)
    header = struct.pack(">IIBBBBB", 1, 1, 8, 2, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(bytes([0, *rgb])))
            + chunk(b"IEND", b""))


class Doc(AnimationDoc):
    """make_animation_cases' document with a list of skins and the strip's two root nodes."""

    def __init__(self):
        super().__init__(None)
        self.json["asset"]["generator"] = "tests/data/skins/make_skin_cases.py"
        self.json["scenes"] = [{"nodes": [0, 1]}]
        self.json["skins"] = []

    def write(self, name):
        self.name = name
        super().write(HERE)


def strip(normal_map):
    doc = Doc()
    positions, colors, joints = [], [], []
    for joint, (x0, x1) in enumerate(((-0.5, 0.0), (0.0, 0.5))):
        positions += [(x0, -HALF_HEIGHT, 0), (x1, -HALF_HEIGHT, 0), (x1, HALF_HEIGHT, 0), (x0, HALF_HEIGHT, 0)]
        colors += [(1, 0, 0, 1) if joint == 0 else (0, 1, 0, 1)] * 4
        joints += [joint] * 4
    n = len(positions)
    attributes = {
        "POSITION": doc.accessor(floats(*[c for p in positions for c in p]), FLOAT, "VEC3", n, ARRAY_BUFFER,
                                 min=[-0.5, -HALF_HEIGHT, 0], max=[0.5, HALF_HEIGHT, 0]),
        "NORMAL": doc.accessor(floats(*[0, 0, 1] * n), FLOAT, "VEC3", n, ARRAY_BUFFER),
    }
    if normal_map:
        attributes["TANGENT"] = doc.accessor(floats(*[1, 0, 0, 1] * n), FLOAT, "VEC4", n, ARRAY_BUFFER)
        attributes["TEXCOORD_0"] = doc.accessor(floats(*[0.5, 0.5] * n), FLOAT, "VEC2", n, ARRAY_BUFFER)
        attributes["JOINTS_0"] = doc.accessor(struct.pack("<%dH" % (4 * n), *[c for j in joints for c in (j, 0, 0, 0)]),
                                              USHORT, "VEC4", n, ARRAY_BUFFER)
        attributes["WEIGHTS_0"] = doc.accessor(floats(*[1, 0, 0, 0] * n), FLOAT, "VEC4", n, ARRAY_BUFFER)
        attributes["JOINTS_1"] = doc.accessor(struct.pack("<%dH" % (4 * n), *[0] * (4 * n)), USHORT, "VEC4", n,
                                              ARRAY_BUFFER)
        attributes["WEIGHTS_1"] = doc.accessor(floats(*[0] * (4 * n)), FLOAT, "VEC4", n, ARRAY_BUFFER)
        image = png_1x1((204, 128, 230))
        doc.json["images"] = [{"uri": "data:image/png;base64," + base64.b64encode(image).decode()}]
        doc.json["textures"] = [{"source": 0}]
        doc.json["materials"][0]["normalTexture"] = {"index": 0}
    else:
        attributes["COLOR_0"] = doc.accessor(floats(*[c for col in colors for c in col]), FLOAT, "VEC4", n,
                                             ARRAY_BUFFER)
        attributes["JOINTS_0"] = doc.accessor(bytes(c for j in joints for c in (j, 0, 0, 0)), UBYTE, "VEC4", n,
                                              ARRAY_BUFFER)
        attributes["WEIGHTS_0"] = doc.accessor(bytes([255, 0, 0, 0] * n), UBYTE, "VEC4", n, ARRAY_BUFFER,
                                               normalized=True)
    indices = [q * 4 + i for q in range(2) for i in (0, 1, 2, 0, 2, 3)]
    idx = doc.accessor(struct.pack("<%dH" % len(indices), *indices), USHORT, "SCALAR", len(indices),
                       ELEMENT_ARRAY_BUFFER)
    doc.json["meshes"].append({"primitives": [{"attributes": attributes, "indices": idx, "material": 0}]})
    doc.json["nodes"] = [
        {"name": "strip", "mesh": 0, "skin": 0, "translation": [5, 5, 5]},
        {"name": "root", "translation": [-0.5, 0, 0], "children": [2]},
        {"name": "bone", "translation": [0.5, 0, 0]},
    ]
    # Inverse bind matrices (column-major): the inverse of each joint's world matrix at rest.
    ibm = doc.accessor(floats(*[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.5, 0, 0, 1],
                              *[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]), FLOAT, "MAT4", 2)
    doc.json["skins"].append({"name": "strip skin", "joints": [1, 2], "inverseBindMatrices": ibm, "skeleton": 1})
    times = doc.accessor(floats(0, 1, 2), FLOAT, "SCALAR", 3, min=[0], max=[2])
    half = math.radians(90) / 2
    bent = (0, 0, math.sin(half), math.cos(half))
    turns = doc.accessor(floats(0, 0, 0, 1, *bent, *bent), FLOAT, "VEC4", 3)
    doc.json["animations"].append({
        "name": "bend",
        "samplers": [{"input": times, "output": turns, "interpolation": "LINEAR"}],
        "channels": [{"sampler": 0, "target": {"node": 2, "path": "rotation"}}],
    })
    return doc


def strip_morphed():
    doc = strip(False)
    primitive = doc.json["meshes"][0]["primitives"][0]
    whole = primitive["attributes"]
    halves = []
    for half in range(2):
        attributes = {}
        for name, accessor in whole.items():
            acc = copy.deepcopy(doc.json["accessors"][accessor])
            view = doc.json["bufferViews"][acc["bufferView"]]
            stride = view["byteLength"] // acc["count"]
            data = bytes(doc.bin[view["byteOffset"] + half * 4 * stride:view["byteOffset"] + (half + 1) * 4 * stride])
            extra = {k: v for k, v in acc.items() if k in ("normalized",)}
            if name == "POSITION":
                extra = {"min": [-0.5 + 0.5 * half, -HALF_HEIGHT, 0], "max": [0.5 * half, HALF_HEIGHT, 0]}
            attributes[name] = doc.accessor(data, acc["componentType"], acc["type"], 4, ARRAY_BUFFER, **extra)
        delta = 0.1 if half == 1 else 0.0
        target = doc.accessor(floats(*[delta, 0, 0] * 4), FLOAT, "VEC3", 4, ARRAY_BUFFER,
                              min=[delta, 0, 0], max=[delta, 0, 0])
        indices = doc.accessor(struct.pack("<6H", 0, 1, 2, 0, 2, 3), USHORT, "SCALAR", 6, ELEMENT_ARRAY_BUFFER)
        halves.append({"attributes": attributes, "indices": indices, "material": 0,
                       "targets": [{"POSITION": target}]})
    doc.json["meshes"][0] = {"primitives": halves, "weights": [1.0]}
    return doc


def bench_grid(path, skinned):
    side, joints = 224, 64
    doc = Doc()
    doc.json["scenes"] = [{"nodes": [0, 1]}]
    grid = [((i % side) / (side - 1) - 0.5, (i // side) / (side - 1) - 0.5) for i in range(side * side)]
    n = len(grid)
    attributes = {
        "POSITION": doc.accessor(floats(*[c for x, y in grid for c in (x, y, 0)]), FLOAT, "VEC3", n, ARRAY_BUFFER,
                                 min=[-0.5, -0.5, 0], max=[0.5, 0.5, 0]),
        "NORMAL": doc.accessor(floats(*[0, 0, 1] * n), FLOAT, "VEC3", n, ARRAY_BUFFER),
    }
    spacing = 1.0 / (joints - 1)
    if skinned:
        influence_joints, influence_weights = [], []
        for x, _ in grid:
            f = (x + 0.5) / spacing
            j = min(int(f), joints - 2)
            w = f - j
            influence_joints += [j, j + 1, 0, 0]
            influence_weights += [1 - w, w, 0, 0]
        attributes["JOINTS_0"] = doc.accessor(bytes(influence_joints), UBYTE, "VEC4", n, ARRAY_BUFFER)
        attributes["WEIGHTS_0"] = doc.accessor(floats(*influence_weights), FLOAT, "VEC4", n, ARRAY_BUFFER)
    quads = [(y * side + x) for y in range(side - 1) for x in range(side - 1)]
    idx = doc.accessor(struct.pack("<%dI" % (6 * len(quads)), *[
        v for q in quads for v in (q, q + 1, q + side + 1, q, q + side + 1, q + side)]), 5125, "SCALAR",
        6 * len(quads), ELEMENT_ARRAY_BUFFER)
    doc.json["meshes"].append({"primitives": [{"attributes": attributes, "indices": idx, "material": 0}]})
    mesh_node = {"name": "grid", "mesh": 0}
    if skinned:
        mesh_node["skin"] = 0
    # Node 1 is the root joint at x = -0.5; node 1 + j is joint j, its parent's child `spacing` along x.
    doc.json["nodes"] = [mesh_node] + [
        {"name": "joint %d" % j, "translation": [-0.5 if j == 0 else spacing, 0, 0],
         **({"children": [2 + j]} if j + 1 < joints else {})} for j in range(joints)]
    if skinned:
        ibm = doc.accessor(floats(*[c for j in range(joints) for c in
                                    (1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.5 - j * spacing, 0, 0, 1)]),
                           FLOAT, "MAT4", joints)
        doc.json["skins"].append({"joints": list(range(1, 1 + joints)), "inverseBindMatrices": ibm})
    else:
        del doc.json["skins"]
    times = doc.accessor(floats(0, 1, 2), FLOAT, "SCALAR", 3, min=[0], max=[2])
    half = math.radians(4) / 2
    swing = doc.accessor(floats(0, 0, 0, 1, 0, 0, math.sin(half), math.cos(half), 0, 0, 0, 1), FLOAT, "VEC4", 3)
    doc.json["animations"].append({
        "name": "curl",
        "samplers": [{"input": times, "output": swing, "interpolation": "LINEAR"}],
        "channels": [{"sampler": 0, "target": {"node": 1 + j, "path": "rotation"}} for j in range(1, joints)],
    })
    doc.json["buffers"][0] = {"byteLength": len(doc.bin), "uri": Path(path).with_suffix(".bin").name}
    Path(path).with_suffix(".bin").write_bytes(bytes(doc.bin))
    Path(path).write_text(json.dumps(doc.json) + "\n")


def broken(name, edit):
    doc = strip(False)
    edit(doc)
    doc.write(name)


def set_bytes(doc, accessor, data):
    view = doc.json["bufferViews"][doc.json["accessors"][accessor]["bufferView"]]
    doc.bin[view["byteOffset"]:view["byteOffset"] + len(data)] = data


def main():
    strip(False).write("strip.gltf")
    strip(True).write("strip_normal_map.gltf")
    strip_morphed().write("strip_morphed.gltf")
    attributes = lambda doc: doc.json["meshes"][0]["primitives"][0]["attributes"]
    # Vertex 4 names joint 2 of a 2-joint skin.
    broken("bad_joint_index.gltf",
           lambda doc: set_bytes(doc, attributes(doc)["JOINTS_0"], bytes([1, 0, 0, 0] * 4 + [2, 0, 0, 0])))

    def negative_weight(doc):
        # Float weights: vertex 0 has (1.5, -0.5).
        weights = bytearray(floats(*[1, 0, 0, 0] * 8))
        weights[0:8] = floats(1.5, -0.5)
        attributes(doc)["WEIGHTS_0"] = doc.accessor(bytes(weights), FLOAT, "VEC4", 8, ARRAY_BUFFER)
    broken("bad_negative_weight.gltf", negative_weight)

    def nan_weight(doc):
        weights = bytearray(floats(*[1, 0, 0, 0] * 8))
        weights[16:20] = struct.pack("<I", 0x7fc00000)  # vertex 1's first weight
        attributes(doc)["WEIGHTS_0"] = doc.accessor(bytes(weights), FLOAT, "VEC4", 8, ARRAY_BUFFER)
    broken("bad_nan_weight.gltf", nan_weight)
    # The weights of vertex 0 sum to 0.5: renormalised, with a warning (not an error).
    broken("weights_half.gltf",
           lambda doc: set_bytes(doc, attributes(doc)["WEIGHTS_0"], bytes([128, 0, 0, 0])))
    broken("bad_short_inverse_bind.gltf", lambda doc: doc.json["accessors"][-3].update(count=1))


if __name__ == "__main__":
    if sys.argv[1:2] == ["--bench-grid"]:
        bench_grid(sys.argv[2], "--unskinned" not in sys.argv[3:])
    else:
        main()
