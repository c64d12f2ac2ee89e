#!/usr/bin/env python3
"""Writes one small glTF (or GLB) per rule of the glTF 2.0 specification that vkphong's loader
enforces or is deliberately lenient about, and cases.tsv: for each file the exit code of
`vkphong info FILE` and the exact line it must print on stderr (empty: nothing at all).
tests/cmake/spec_rules.cmake turns every row into a test. Run once; the outputs are committed.
The output is deterministic: running it again rewrites the same bytes.

Every case starts from the same valid document: one triangle (POSITION with min/max, UNSIGNED_SHORT
indices) in a base64 data: buffer, one node, one scene; `base` is that document unchanged and
must load silently, so each other case breaks exactly the one rule it is named after. The
README's "What the loader enforces" table names the rule behind each case."""
import base64
import json
import struct
from pathlib import Path

HERE = Path(__file__).resolve().parent

FLOAT, UBYTE, USHORT, UINT, BYTE, SHORT = 5126, 5121, 5123, 5125, 5120, 5122
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
IDENTITY = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]


class Doc:
    """The base triangle; views and accessors are appended by the cases."""

    def __init__(self):
        self.bin = bytearray()
        self.json = {
            "asset": {"version": "2.0", "generator": "tests/data/spec_rules/make_cases.py"},
            "scene": 0,
            "scenes": [{"nodes": [0]}],
            "nodes": [{"mesh": 0}],
            "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
            "buffers": [{}],
            "bufferViews": [],
            "accessors": [],
        }
        self.accessor(self.view(floats(0, 0, 0, 1, 0, 0, 0, 1, 0), ARRAY_BUFFER), FLOAT, "VEC3", 3,
                      min=[0, 0, 0], max=[1, 1, 0])
        self.accessor(self.view(ushorts(0, 1, 2), ELEMENT_ARRAY_BUFFER), USHORT, "SCALAR", 3)

    def view(self, data, target=None, stride=None):
        """Appends data (4-byte aligned) as a new bufferView; returns its index."""
        self.bin.extend(b"\0" * (-len(self.bin) % 4))
        view = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if target is not None:
            view["target"] = target
        if stride is not None:
            view["byteStride"] = stride
        self.bin.extend(data)
        self.json["bufferViews"].append(view)
        return len(self.json["bufferViews"]) - 1

    def accessor(self, view, component_type, type_, count, **extra):
        acc = {"componentType": component_type, "type": type_, "count": count}
        if view is not None:
            acc["bufferView"] = view
        acc.update(extra)
        self.json["accessors"].append(acc)
        return len(self.json["accessors"]) - 1

    @property
    def prim(self):
        return self.json["meshes"][0]["primitives"][0]

    def animation(self, times=(0, 1), path="translation", interpolation=None, output=None):
        """A channel animating node 0's `path`; returns the animation object."""
        t = self.accessor(self.view(floats(*times)), FLOAT, "SCALAR", len(times),
                          min=[min(times)], max=[max(times)])
        if output is None:
            output = self.accessor(self.view(floats(*[0.0] * 3 * len(times))), FLOAT, "VEC3", len(times))
        sampler = {"input": t, "output": output}
        if interpolation:
            sampler["interpolation"] = interpolation
        anim = {"samplers": [sampler], "channels": [{"sampler": 0, "target": {"node": 0, "path": path}}]}
        self.json.setdefault("animations", []).append(anim)
        return anim

    def skin_attributes(self):
        self.prim["attributes"]["JOINTS_0"] = self.accessor(self.view(bytes(12), ARRAY_BUFFER), UBYTE, "VEC4", 3)
        self.prim["attributes"]["WEIGHTS_0"] = self.accessor(
            self.view(floats(*[1, 0, 0, 0] * 3), ARRAY_BUFFER), FLOAT, "VEC4", 3)

    def skin(self, joints=(1,), matrices=1):
        """Node 0 skinned by joints (node 1 is added as the joint); returns the skin."""
        self.skin_attributes()
        self.json["nodes"][0]["skin"] = 0
        self.json["nodes"].append({})
        self.json["scenes"][0]["nodes"].append(1)
        ibm = self.accessor(self.view(floats(*IDENTITY * matrices)), FLOAT, "MAT4", matrices)
        skin = {"inverseBindMatrices": ibm, "joints": list(joints)}
        self.json["skins"] = [skin]
        return skin

    def morph_target(self):
        self.prim["targets"] = [{"POSITION": self.accessor(None, FLOAT, "VEC3", 3, min=[0, 0, 0], max=[0, 0, 0])}]

    def text(self):
        self.json["buffers"][0] = {
            "byteLength": len(self.bin),
            "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(self.bin)).decode(),
        }
        return dump(self.json)


def dump(document):
    """One line per top-level property: small files that still read well in a diff."""
    lines = [f"  {json.dumps(key)}: {json.dumps(value)}" for key, value in document.items()]
    return "{\n" + ",\n".join(lines) + "\n}\n"


def floats(*values):
    return struct.pack("<%df" % len(values), *values)


def ushorts(*values):
    return struct.pack("<%dH" % len(values), *values)


def chunk(kind, data):
    return struct.pack("<I4s", len(data), kind) + data


def glb(doc, chunks=None, version=2, length=None, buffer_length=None):
    """doc as a GLB: its buffer becomes the BIN chunk; chunks (a function of the JSON and BIN
    chunks' bytes) may rearrange them."""
    doc.json["buffers"][0] = {"byteLength": len(doc.bin) if buffer_length is None else buffer_length}
    text = json.dumps(doc.json).encode()
    text += b" " * (-len(text) % 4)
    data = bytes(doc.bin) + b"\0" * (-len(doc.bin) % 4)
    body = chunks(text, data) if chunks else chunk(b"JSON", text) + chunk(b"BIN\0", data)
    total = 12 + len(body)
    return struct.pack("<4sII", b"glTF", version, total if length is None else length) + body


CASES = []  # (name, exit code, stderr line after "error: NAME: " / "warning: NAME: ", writer)


def case(name, code, message, ext="gltf"):
    """Registers the function it decorates: it edits a fresh Doc (and may return the file's
    bytes or text itself)."""
    def register(edit):
        CASES.append((f"{name}.{ext}", code, message, edit))
        return edit
    return register


def error(name, message, ext="gltf"):
    return case(name, 2, message, ext)


def warning(name, message):
    return case(name, 0, message)


def valid(name, ext="gltf"):
    return case(name, 0, "", ext)


def json_of(d):
    return d.json


# --- valid files: the base and the legal patterns the rules must not forbid -------------------
valid("base")(lambda d: None)


@valid("accessor_without_buffer_view")
def _(d):  # all zeros (KHR_draco_mesh_compression's accessors have no bufferView either)
    d.morph_target()


@valid("sparse_accessor")
def _(d):
    d.json["accessors"][0]["sparse"] = {
        "count": 2, "indices": {"bufferView": d.view(ushorts(0, 2)), "componentType": USHORT},
        "values": {"bufferView": d.view(floats(0, 0, 0, 0, 1, 0))}}


@valid("sparse_without_buffer_view")
def _(d):
    acc = d.accessor(None, FLOAT, "VEC3", 3, min=[0, 0, 0], max=[0, 1, 0], sparse={
        "count": 1, "indices": {"bufferView": d.view(ushorts(2, 0)), "componentType": USHORT},
        "values": {"bufferView": d.view(floats(0, 1, 0))}})
    d.prim["targets"] = [{"POSITION": acc}]


@valid("animation")
def _(d):
    d.animation()
    d.animation(times=(0, 0.5, 1), path="rotation", interpolation="STEP",
                output=d.accessor(d.view(floats(*[0, 0, 0, 1] * 3)), FLOAT, "VEC4", 3))


@valid("animation_cubic_weights")
def _(d):
    d.morph_target()
    d.animation(path="weights", interpolation="CUBICSPLINE",
                output=d.accessor(d.view(floats(*[0.0] * 6)), FLOAT, "SCALAR", 6))


@valid("skin")
def _(d):
    d.skin()


@valid("cameras")
def _(d):
    d.json["cameras"] = [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1}},
                         {"type": "orthographic", "orthographic": {"xmag": 1, "ymag": 1, "znear": 0, "zfar": 10}}]


valid("glb", "glb")(lambda d: glb(d))


@valid("quantized_with_extensions")
def _(d):  # also the `vkphong info` extension and compression lines' case (tests/cmake/info.cmake)
    d.json.update(extensionsUsed=["KHR_mesh_quantization", "KHR_texture_transform"],
                  extensionsRequired=["KHR_mesh_quantization"])
    d.prim["attributes"]["POSITION"] = d.accessor(d.view(struct.pack("<12h", 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0),
                                                         ARRAY_BUFFER, stride=8), SHORT, "VEC3", 3,
                                                  min=[0, 0, 0], max=[1, 1, 0])

# --- asset, extensions, scenes -------------------------------------------------------------------
error("top_level_array", "the top level is array, not an object")(lambda d: "[]\n")
error("asset_missing", "required property 'asset' is missing")(lambda d: d.json.pop("asset"))
error("version_pattern", "asset.version: '2' is not of the form MAJOR.MINOR")(
    lambda d: d.json["asset"].update(version="2"))
error("version_major_3", "asset.version: glTF 3.0 is not supported (only 2.x)")(
    lambda d: d.json["asset"].update(version="3.0"))
error("min_version_2_1", "asset.minVersion: '2.1' is not 2.0 (this loader implements glTF 2.0)")(
    lambda d: d.json["asset"].update(minVersion="2.1"))
error("extension_required_unknown", "extensionsRequired: unsupported extension EXT_unknown")(
    lambda d: d.json.update(extensionsUsed=["EXT_unknown"], extensionsRequired=["EXT_unknown"]))
error("scene_index_oob", "scene: index 5 out of range (1 scenes)")(lambda d: d.json.update(scene=5))
error("scene_node_oob", "scenes[0].nodes: index 3 out of range (1 nodes)")(
    lambda d: d.json["scenes"][0].update(nodes=[3]))
error("scene_duplicate_node", "scenes[0].nodes: lists node 0 twice")(
    lambda d: d.json["scenes"][0].update(nodes=[0, 0]))

# --- buffers and buffer views --------------------------------------------------------------------
error("buffer_without_uri", "buffers[0]: no uri (only the first buffer of a GLB with a BIN chunk may omit it)")(
    lambda d: d.text().replace('"uri"', '"comment"'))
error("buffer_bad_base64", "buffers[0].uri: data: URI is not valid base64")(
    lambda d: dump({**d.json, "buffers": [{"byteLength": 4, "uri": "data:application/octet-stream;base64,@@@@"}]}))
error("buffer_data_shorter", "buffers[0].byteLength: 400 but the data: URI holds 42 bytes")(
    lambda d: (d.text(), d.json["buffers"][0].update(byteLength=400), dump(d.json))[2])
error("buffer_file_missing", "buffers[0].uri: cannot open 'missing.bin'")(
    lambda d: dump({**d.json, "buffers": [{"byteLength": 42, "uri": "missing.bin"}]}))
error("view_past_buffer", "bufferViews[0]: byteOffset 0 + byteLength 300 is outside the buffer (42 bytes)")(
    lambda d: d.json["bufferViews"][0].update(byteLength=300))
error("view_zero_length", "bufferViews[0]: byteOffset 0 + byteLength 0 is outside the buffer (42 bytes)")(
    lambda d: d.json["bufferViews"][0].update(byteLength=0))
error("view_stride_not_multiple_of_4", "bufferViews[0].byteStride: 14 is not a multiple of 4 in 4..252")(
    lambda d: d.json["bufferViews"][0].update(byteStride=14))
error("view_stride_over_252", "bufferViews[0].byteStride: 256 is not a multiple of 4 in 4..252")(
    lambda d: d.json["bufferViews"][0].update(byteStride=256))
error("view_target_invalid",
      "bufferViews[0].target: 34000 is not ARRAY_BUFFER (34962) or ELEMENT_ARRAY_BUFFER (34963)")(
    lambda d: d.json["bufferViews"][0].update(target=34000))

# --- accessors -----------------------------------------------------------------------------------
error("accessor_component_type", "accessors[0].componentType: 5124 is not a glTF component type")(
    lambda d: d.json["accessors"][0].update(componentType=5124))
error("accessor_count_zero", "accessors[0].count: must be at least 1")(
    lambda d: d.json["accessors"][0].update(count=0))
error("accessor_type", "accessors[0].type: 'VEC5' is not a glTF accessor type")(
    lambda d: d.json["accessors"][0].update(type="VEC5"))
error("accessor_view_oob", "accessors[0].bufferView: index 9 out of range (2 bufferViews)")(
    lambda d: d.json["accessors"][0].update(bufferView=9))
error("accessor_offset_without_view", "accessors[2].byteOffset: is set but bufferView is not")(
    lambda d: d.accessor(None, FLOAT, "VEC3", 3, byteOffset=0))
error("accessor_past_view", "accessors[0]: needs 48 bytes from byteOffset 0 of bufferView 0, which has 36")(
    lambda d: d.json["accessors"][0].update(count=4))
error("accessor_stride_below_element", "accessors[0]: element size 12 is larger than bufferView 0's byteStride 8")(
    lambda d: d.json["bufferViews"][0].update(byteStride=8))
error("accessor_offset_unaligned",
      "accessors[1].byteOffset: byteOffset 1 (37 in the buffer) is not a multiple of the component size 2")(
    lambda d: d.json["accessors"][1].update(byteOffset=1))


@error("accessor_total_offset_unaligned",
       "accessors[2].byteOffset: byteOffset 0 (42 in the buffer) is not a multiple of the component size 4")
def _(d):
    view = d.view(bytes(16))
    d.json["bufferViews"][view]["byteOffset"] -= 2  # 42: a multiple of 2, not of 4
    d.accessor(view, FLOAT, "SCALAR", 1)


error("accessor_normalized_float",
      "accessors[0].normalized: FLOAT accessors cannot be normalized (only 8- and 16-bit integers)")(
    lambda d: d.json["accessors"][0].update(normalized=True))
error("accessor_min_length", "accessors[0].min: 2 values for 3 components")(
    lambda d: d.json["accessors"][0].update(min=[0, 0]))


def sparse(d, count, index_view, value_view, index_type=USHORT, **parts):
    d.json["accessors"][0]["sparse"] = {
        "count": count,
        "indices": {"bufferView": index_view, "componentType": index_type, **parts.get("indices", {})},
        "values": {"bufferView": value_view, **parts.get("values", {})}}


error("sparse_count_zero", "accessors[0].sparse.count: must be at least 1")(
    lambda d: sparse(d, 0, d.view(ushorts(0, 1)), d.view(floats(0, 0, 0))))
error("sparse_count_over_count", "accessors[0].sparse.count: 4 is not in 1..count")(
    lambda d: sparse(d, 4, d.view(ushorts(0, 1, 2, 3)), d.view(floats(*[0.0] * 12))))
# Past 2^31: the count as written, not as a 32-bit int would hold it.
error("sparse_count_past_int", "accessors[0].sparse.count: 2147483648 is not in 1..count")(
    lambda d: sparse(d, 2147483648, d.view(ushorts(0, 1)), d.view(floats(0, 0, 0))))
error("sparse_index_type", "accessors[0].sparse.indices.componentType: 5126 is not an unsigned integer type")(
    lambda d: sparse(d, 1, d.view(ushorts(0, 1)), d.view(floats(0, 0, 0)), index_type=FLOAT))
error("sparse_indices_past_view", "accessors[0].sparse.indices: needs 4 bytes from byteOffset 2 of bufferView 2, which has 4")(
    lambda d: sparse(d, 2, d.view(ushorts(0, 1)), d.view(floats(*[0.0] * 6)), indices={"byteOffset": 2}))
error("sparse_index_oob", "accessors[0].sparse.indices: index 7 >= accessor count 3")(
    lambda d: sparse(d, 2, d.view(ushorts(0, 7)), d.view(floats(*[0.0] * 6))))
error("sparse_indices_not_increasing", "accessors[0].sparse.indices: index 0 follows 2 (they must strictly increase)")(
    lambda d: sparse(d, 2, d.view(ushorts(2, 0)), d.view(floats(*[0.0] * 6))))
error("sparse_view_with_target",
      "accessors[0].sparse.indices.bufferView: bufferView 2 has a byteStride or target, which sparse data must not have")(
    lambda d: sparse(d, 1, d.view(ushorts(0, 1), ELEMENT_ARRAY_BUFFER), d.view(floats(0, 0, 0))))
error("sparse_values_unaligned",
      "accessors[0].sparse.values: byteOffset 2 (50 in the buffer) is not a multiple of the component size 4")(
    lambda d: sparse(d, 1, d.view(ushorts(0, 1)), d.view(floats(0, 0, 0, 0)), values={"byteOffset": 2}))

# --- meshes --------------------------------------------------------------------------------------
error("mesh_no_primitives", "meshes[0].primitives: must not be empty")(
    lambda d: d.json["meshes"][0].update(primitives=[]))
error("attribute_accessor_oob", "meshes[0].primitives[0].attributes.POSITION: index 9 out of range (2 accessors)")(
    lambda d: d.prim["attributes"].update(POSITION=9))
error("primitive_mode_7", "meshes[0].primitives[0].mode: mode 7 is not a glTF primitive mode (0..6)")(
    lambda d: d.prim.update(mode=7))
error("material_oob", "meshes[0].primitives[0].material: index 2 out of range (0 materials)")(
    lambda d: d.prim.update(material=2))
error("position_missing", "meshes[0].primitives[0].attributes: POSITION is required")(
    lambda d: d.prim.update(attributes={"NORMAL": 0}))
error("attribute_count_mismatch", "meshes[0].primitives[0].attributes.TEXCOORD_0: count 2 differs from POSITION's 3")(
    lambda d: d.prim["attributes"].update(TEXCOORD_0=d.accessor(d.view(floats(0, 0, 1, 1), ARRAY_BUFFER), FLOAT, "VEC2", 2)))
error("position_format",
      "meshes[0].primitives[0].attributes.POSITION: accessor 2 has 2 components per element, which this attribute does not allow")(
    lambda d: d.prim["attributes"].update(POSITION=d.accessor(d.view(floats(0, 0, 1, 0, 0, 1), ARRAY_BUFFER), FLOAT, "VEC2", 3,
                                                              min=[0, 0], max=[1, 1])))
error("indices_format", "meshes[0].primitives[0].indices: accessor 2 componentType FLOAT is not allowed here")(
    lambda d: d.prim.update(indices=d.accessor(d.view(floats(0, 1, 2), ELEMENT_ARRAY_BUFFER), FLOAT, "SCALAR", 3)))
error("index_oob", "meshes[0].primitives[0].indices: index 3 >= vertex count 3")(
    lambda d: d.prim.update(indices=d.accessor(d.view(ushorts(0, 1, 3), ELEMENT_ARRAY_BUFFER), USHORT, "SCALAR", 3)))


@error("index_restart_value", "meshes[0].primitives[0].indices: index 255 is the primitive restart value of UNSIGNED_BYTE")
def _(d):  # 256 vertices (all zeros), so 255 is in range
    d.prim["attributes"]["POSITION"] = d.accessor(None, FLOAT, "VEC3", 256, min=[0, 0, 0], max=[0, 0, 0])
    d.prim["indices"] = d.accessor(d.view(bytes([0, 1, 255]), ELEMENT_ARRAY_BUFFER), UBYTE, "SCALAR", 3)


error("indices_with_stride",
      "meshes[0].primitives[0].indices: bufferView 2 has a byteStride, which index data must not have")(
    lambda d: d.prim.update(indices=d.accessor(d.view(ushorts(0, 0, 1, 0, 2, 0), ELEMENT_ARRAY_BUFFER, stride=4),
                                               USHORT, "SCALAR", 3)))
error("triangles_not_multiple_of_3", "meshes[0].primitives[0]: 2 vertices/indices is not a multiple of 3 for TRIANGLES")(
    lambda d: d.json["accessors"][1].update(count=2))
error("position_not_finite", "meshes[0].primitives[0].attributes.POSITION: element 1 is not finite (NaN or infinity)")(
    lambda d: d.prim["attributes"].update(POSITION=d.accessor(
        d.view(floats(0, 0, 0, float("nan"), 0, 0, 0, 1, 0), ARRAY_BUFFER), FLOAT, "VEC3", 3, min=[0, 0, 0], max=[1, 1, 0])))
error("joints_format",
      "meshes[0].primitives[0].attributes.JOINTS_0: accessor 2 componentType UNSIGNED_BYTE normalized is not allowed here")(
    lambda d: (d.skin_attributes(), d.json["accessors"][2].update(normalized=True)))
error("joints_without_weights", "meshes[0].primitives[0].attributes: 1 JOINTS_n but 0 WEIGHTS_n attributes")(
    lambda d: (d.skin_attributes(), d.prim["attributes"].pop("WEIGHTS_0")))
error("target_without_base", "meshes[0].primitives[0].targets[0].NORMAL: the primitive has no NORMAL attribute to morph")(
    lambda d: d.prim.update(targets=[{"NORMAL": d.accessor(None, FLOAT, "VEC3", 3)}]))
error("target_count_mismatch", "meshes[0].primitives[0].targets[0].POSITION: count 2 differs from the attribute's 3")(
    lambda d: d.prim.update(targets=[{"POSITION": d.accessor(None, FLOAT, "VEC3", 2)}]))

error("target_not_finite", "meshes[0].primitives[0].targets[0].POSITION: element 2 is not finite (NaN or infinity)")(
    lambda d: d.prim.update(targets=[{"POSITION": d.accessor(
        d.view(floats(0, 0, 0, 0, 0, 0, 0, float("nan"), 0), ARRAY_BUFFER), FLOAT, "VEC3", 3)}]))
error("target_format",
      "meshes[0].primitives[0].targets[0].POSITION: accessor 2 componentType UNSIGNED_BYTE is not allowed here")(
    lambda d: d.prim.update(targets=[{"POSITION": d.accessor(d.view(bytes(12), ARRAY_BUFFER), UBYTE, "VEC3", 3)}]))


@error("primitives_unequal_targets",
       "meshes[0].primitives[1].targets: 0 morph targets, but primitive 0 has 1 (all must have the same number)")
def _(d):
    d.morph_target()
    d.json["meshes"][0]["primitives"].append({"attributes": {"POSITION": 0}})


error("mesh_weights_count", "meshes[0].weights: 2 weights for 1 morph targets")(
    lambda d: (d.morph_target(), d.json["meshes"][0].update(weights=[0.5, 0.5])))

# --- nodes and skins -----------------------------------------------------------------------------
error("node_child_oob", "nodes[0].children: index 4 out of range (1 nodes)")(
    lambda d: d.json["nodes"][0].update(children=[4]))
error("node_mesh_oob", "nodes[0].mesh: index 2 out of range (1 meshes)")(
    lambda d: d.json["nodes"][0].update(mesh=2))
error("node_matrix_length", "nodes[0].matrix: expected 16 numbers, got 15")(
    lambda d: d.json["nodes"][0].update(matrix=IDENTITY[:15]))
error("node_matrix_and_trs", "nodes[0]: has both a matrix and translation/rotation/scale (only one or the other)")(
    lambda d: d.json["nodes"][0].update(matrix=IDENTITY, translation=[1, 0, 0]))
error("node_two_parents", "nodes[2]: has two parents (nodes 0 and 1)")(
    lambda d: d.json.update(nodes=[{"children": [2]}, {"children": [2]}, {"mesh": 0}], scenes=[{"nodes": [0, 1]}]))
error("node_cycle", "nodes[0]: is part of a cycle in the node hierarchy")(
    lambda d: d.json["nodes"][0].update(children=[0]))
error("scene_root_not_root", "scenes[0].nodes: node 1 is not a root (its parent is node 0)")(
    lambda d: d.json.update(nodes=[{"children": [1]}, {"mesh": 0}], scenes=[{"nodes": [0, 1]}]))
error("node_skin_without_mesh", "nodes[1].skin: a node with a skin needs a mesh")(
    lambda d: (d.skin(joints=[0]), d.json["nodes"][0].pop("skin"), d.json["nodes"][1].update(skin=0)))
error("node_skin_without_joints", "nodes[0].skin: mesh 0's primitive 0 has no JOINTS_0 and WEIGHTS_0 for the skin")(
    lambda d: (d.skin(), d.prim["attributes"].pop("JOINTS_0"), d.prim["attributes"].pop("WEIGHTS_0")))
error("node_weights_count", "nodes[0].weights: 2 weights for the 1 morph targets of mesh 0")(
    lambda d: (d.morph_target(), d.json["nodes"][0].update(weights=[1, 0])))
error("node_weights_without_mesh", "nodes[1].weights: a node with weights needs a mesh")(
    lambda d: d.json.update(nodes=[{"mesh": 0}, {"weights": [1]}], scenes=[{"nodes": [0, 1]}]))
error("skin_joint_oob", "skins[0].joints: index 7 out of range (2 nodes)")(lambda d: d.skin(joints=[7]))
error("skin_joints_empty", "skins[0].joints: must not be empty")(lambda d: d.skin(joints=[]))
error("skin_joints_duplicate", "skins[0].joints: lists node 1 twice")(lambda d: d.skin(joints=[1, 1], matrices=2))
error("skin_ibm_format",
      "skins[0].inverseBindMatrices: accessor 5 has 9 components per element, which this attribute does not allow")(
    lambda d: d.skin().update(inverseBindMatrices=d.accessor(d.view(floats(*[0.0] * 9)), FLOAT, "MAT3", 1)))
error("skin_ibm_count", "skins[0].inverseBindMatrices: accessor 4 has 1 matrices for 2 joints")(
    lambda d: d.skin(joints=[0, 1]))


@error("skin_ibm_stride",
       "skins[0].inverseBindMatrices: bufferView 4 has a byteStride, which inverse bind matrices must not have")
def _(d):
    d.skin()
    d.json["bufferViews"][4]["byteStride"] = 64


# --- cameras -------------------------------------------------------------------------------------
def camera(d, **cam):
    d.json["cameras"] = [cam]


error("camera_type", "cameras[0].type: 'fisheye' is not perspective or orthographic")(
    lambda d: camera(d, type="fisheye"))
error("camera_object_missing", "cameras[0]: required property 'perspective' is missing")(
    lambda d: camera(d, type="perspective"))
error("camera_yfov_zero", "cameras[0].perspective.yfov: 0 is not greater than 0")(
    lambda d: camera(d, type="perspective", perspective={"yfov": 0, "znear": 0.1}))
error("camera_zfar_below_znear", "cameras[0].perspective.zfar: 0.5 is not greater than znear 1")(
    lambda d: camera(d, type="perspective", perspective={"yfov": 1, "znear": 1, "zfar": 0.5}))
error("camera_ortho_zero_mag", "cameras[0].orthographic: xmag and ymag must not be 0")(
    lambda d: camera(d, type="orthographic", orthographic={"xmag": 0, "ymag": 1, "znear": 0, "zfar": 1}))

error("light_spot_cone", "extensions.KHR_lights_punctual.lights[0].spot: cone angles 0.5 and 0.5 are not "
      "0 <= innerConeAngle < outerConeAngle <= pi/2")(
    lambda d: d.json.update(extensionsUsed=["KHR_lights_punctual"], extensions={"KHR_lights_punctual": {
        "lights": [{"type": "spot", "spot": {"innerConeAngle": 0.5, "outerConeAngle": 0.5}}]}}))

# --- images and textures -------------------------------------------------------------------------
error("image_uri_and_view", "images[0]: needs exactly one of uri and bufferView")(
    lambda d: d.json.update(images=[{"uri": "a.png", "bufferView": 0, "mimeType": "image/png"}]))
error("image_neither_uri_nor_view", "images[0]: needs exactly one of uri and bufferView")(
    lambda d: d.json.update(images=[{}]))
error("image_view_without_mime_type", "images[0]: mimeType is required for an image in a bufferView")(
    lambda d: d.json.update(images=[{"bufferView": d.view(bytes(8))}]))
error("image_view_with_stride", "images[0].bufferView: bufferView 2 has a byteStride, which image data must not have")(
    lambda d: d.json.update(images=[{"bufferView": d.view(bytes(8), stride=4), "mimeType": "image/png"}]))
error("texture_source_oob", "textures[0].source: index 3 out of range (0 images)")(
    lambda d: d.json.update(textures=[{"source": 3}]))

# --- animations ----------------------------------------------------------------------------------
error("animation_no_channels", "animations[0].channels: must not be empty")(
    lambda d: d.animation().update(channels=[]))
error("animation_sampler_oob", "animations[0].channels[0].sampler: index 3 out of range (1 samplers)")(
    lambda d: d.animation()["channels"][0].update(sampler=3))
error("animation_path", "animations[0].channels[0].target.path: 'color' is not translation, rotation, scale or weights")(
    lambda d: d.animation(path="color"))
error("animation_interpolation", "animations[0].samplers[0].interpolation: 'SMOOTH' is not LINEAR, STEP or CUBICSPLINE")(
    lambda d: d.animation(interpolation="SMOOTH"))
error("animation_input_format", "animations[0].samplers[0].input: accessor 2 componentType UNSIGNED_SHORT is not allowed here")(
    lambda d: d.json["accessors"][2].update(componentType=USHORT) if d.animation() else None)
error("animation_times_not_increasing", "animations[0].samplers[0].input: time 1 (0) is not after time 0 (0)")(
    lambda d: d.animation(times=(0, 0)))
error("animation_time_negative", "animations[0].samplers[0].input: time 0 is negative (-1)")(
    lambda d: d.animation(times=(-1, 1)))
error("animation_cubic_one_keyframe", "animations[0].samplers[0].input: CUBICSPLINE needs at least 2 keyframes")(
    lambda d: d.animation(times=(0,), interpolation="CUBICSPLINE"))
error("animation_output_count",
      "animations[0].samplers[0].output: accessor 3 has 2 elements; 2 keyframes of CUBICSPLINE translation need 6")(
    lambda d: d.animation(interpolation="CUBICSPLINE"))
error("animation_output_format",
      "animations[0].samplers[0].output: accessor 3 has 3 components per element, which this attribute does not allow")(
    lambda d: d.animation(path="rotation"))
error("animation_duplicate_target", "animations[0].channels[1].target: node 0's translation is animated by an earlier channel too")(
    lambda d: d.animation()["channels"].append({"sampler": 0, "target": {"node": 0, "path": "translation"}}))
error("animation_node_with_matrix", "animations[0].channels[0].target: node 0's translation cannot be animated: the node has a matrix")(
    lambda d: (d.json["nodes"][0].update(matrix=IDENTITY), d.animation()))
error("animation_weights_without_morph_targets",
      "animations[0].channels[0].target: node 0's weights cannot be animated: the node has no mesh with morph targets")(
    lambda d: d.animation(path="weights"))
error("animation_weights_output_count",
      "animations[0].samplers[0].output: accessor 3 has 3 elements; 2 keyframes of LINEAR weights need 2")(
    lambda d: (d.morph_target(), d.animation(path="weights", output=d.accessor(d.view(floats(0, 1, 0)), FLOAT, "SCALAR", 3))))
error("animation_cubic_weights_output_count",
      "animations[0].samplers[0].output: accessor 3 has 2 elements; 2 keyframes of CUBICSPLINE weights need 6")(
    lambda d: (d.morph_target(), d.animation(path="weights", interpolation="CUBICSPLINE",
                                             output=d.accessor(d.view(floats(0, 1)), FLOAT, "SCALAR", 2))))

# --- GLB container -------------------------------------------------------------------------------
error("glb_short_header", "GLB header: file is 9 bytes, shorter than the 12-byte header", "glb")(
    lambda d: glb(d)[:9])
error("glb_version_1", "GLB header: version 1 (only 2 is supported)", "glb")(lambda d: glb(d, version=1))
error("glb_length_past_end", "GLB header: length 4096 runs past the end of the file (672 bytes)", "glb")(
    lambda d: glb(d, length=4096))
error("glb_first_chunk_bin", "GLB chunk 0: the first chunk is not JSON", "glb")(
    lambda d: glb(d, lambda text, data: chunk(b"BIN\0", data) + chunk(b"JSON", text)))
error("glb_chunk_unaligned", "GLB chunk 0: chunk length 599 is not a multiple of 4", "glb")(
    lambda d: glb(d, lambda text, data: chunk(b"JSON", text.rstrip(b" ")) + chunk(b"BIN\0", data)))
error("glb_second_json_chunk", "GLB chunk 2: a second JSON chunk", "glb")(
    lambda d: glb(d, lambda text, data: chunk(b"JSON", text) + chunk(b"BIN\0", data) + chunk(b"JSON", text)))
error("glb_bin_not_second", "GLB chunk 2: a BIN chunk must be the second chunk", "glb")(
    lambda d: glb(d, lambda text, data: chunk(b"JSON", text) + chunk(b"XTRA", b"") + chunk(b"BIN\0", data)))
error("glb_bin_shorter_than_buffer", "buffers[0].byteLength: 64 is more than the GLB BIN chunk's 44 bytes", "glb")(
    lambda d: glb(d, buffer_length=64))

# --- lenient: loads, with one warning ------------------------------------------------------------
warning("image_bad_base64", "images[0].uri: data: URI is not valid base64; using a neutral 1x1 image")(
    lambda d: d.json.update(images=[{"uri": "data:image/png;base64,@@@@"}], textures=[{"source": 0}],
                            materials=[{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]))
warning("position_without_bounds", "meshes[0].primitives[0].attributes.POSITION: accessor 0 has no min and max, "
        "which the spec requires here; bounds come from the data")(
    lambda d: (d.json["accessors"][0].pop("min"), d.json["accessors"][0].pop("max")))
warning("position_bounds_mismatch", "meshes[0].primitives[0].attributes.POSITION: accessor 0's min/max 0..2 of "
        "component 0 differ from the data's 0..1; bounds come from the data")(
    lambda d: d.json["accessors"][0].update(max=[2, 1, 0]))
warning("attribute_unknown_semantic", "meshes[0].primitives[0].attributes.TEXCOORD: is not a glTF attribute "
        "semantic (application-specific ones start with '_'); ignored")(
    lambda d: d.prim["attributes"].update(TEXCOORD=d.accessor(d.view(floats(*[0.0] * 6), ARRAY_BUFFER), FLOAT, "VEC2", 3)))
warning("vertex_data_unaligned", "meshes[0].primitives[0].attributes.TEXCOORD_0: accessor 2 is not aligned to 4 "
        "bytes as vertex data must be; read anyway")(
    lambda d: d.prim["attributes"].update(TEXCOORD_0=d.accessor(d.view(bytes(6), ARRAY_BUFFER), UBYTE, "VEC2", 3,
                                                                normalized=True)))


@warning("vertex_view_shared_without_stride",
         "meshes[0].primitives[0]: two attributes share bufferView 0 without a byteStride; read as tightly packed")
def _(d):
    d.json["bufferViews"][0]["byteLength"] = 36 + 24  # the positions, then the texture coordinates
    d.bin[36:36] = floats(0, 0, 1, 0, 0, 1)
    d.json["bufferViews"][1]["byteOffset"] = 60
    d.prim["attributes"]["TEXCOORD_0"] = d.accessor(0, FLOAT, "VEC2", 3, byteOffset=36)


warning("rotation_not_unit", "nodes[0].rotation: is not a unit quaternion (length 2); normalised")(
    lambda d: d.json["nodes"][0].update(rotation=[0, 0, 0, 2]))


def main():
    for old in HERE.glob("*.gl*"):
        old.unlink()
    rows = ["# file\texit code\tthe one line vkphong info prints on stderr (empty: none)"]
    for file, code, message, edit in CASES:
        doc = Doc()
        out = edit(doc)
        if not isinstance(out, (str, bytes)):
            out = doc.text()
        if isinstance(out, str):
            (HERE / file).write_text(out)
        else:
            (HERE / file).write_bytes(out)
        line = "" if not message else ("error: " if code == 2 else "warning: ") + f"{file}: {message}"
        rows.append(f"{file}\t{code}\t{line}")
    (HERE / "cases.tsv").write_text("\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
