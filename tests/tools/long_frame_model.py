"""Writes a glTF whose one frame takes minutes on a CPU driver but stays inside every load limit:
100 nodes each draw 30,000 copies of one large triangle (indices 0 1 2 again and again), so every
pixel is rasterised three million times. Usage: long_frame_model.py OUT.gltf"""
import base64
import json
import struct
import sys

TRIANGLES = 30000
NODES = 100

positions = struct.pack("<9f", -1, -1, 0, 3, -1, 0, -1, 3, 0)
indices = struct.pack("<3H", 0, 1, 2) * TRIANGLES
data = positions + indices
model = {
    "asset": {"version": "2.0"},
    "scene": 0,
    "scenes": [{"nodes": list(range(NODES))}],
    "nodes": [{"mesh": 0} for _ in range(NODES)],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
    "buffers": [{"byteLength": len(data),
                 "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
    "bufferViews": [{"buffer": 0, "byteLength": len(positions)},
                    {"buffer": 0, "byteOffset": len(positions), "byteLength": len(indices)}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                   "min": [-1, -1, 0], "max": [3, 3, 0]},
                  {"bufferView": 1, "componentType": 5123, "count": 3 * TRIANGLES, "type": "SCALAR"}],
}
with open(sys.argv[1], "w") as out:
    json.dump(model, out)
