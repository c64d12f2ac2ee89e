#!/usr/bin/env python3
"""Writes the shadow tests' models (tests/unit/app/test_shadows.cpp): plain glTF files with an
embedded buffer and no textures, so every shadow edge they cast can be computed exactly.

  floor.gltf        a 20 x 20 floor at y = 0, facing +Y (the acne tests)
  floor_quad.gltf   the floor and a 1 x 1 quad at y = 1.5 above its centre, facing +Y
  floor_pole.gltf   the floor and a 0.2 x 2 x 0.2 pole standing on its centre
  point_box.gltf    a 6 x 6 x 6 room centred on the origin (walls facing in) and six 0.5-wide
                    cubes 1.2 from its centre, one on each axis: a point light at the centre
                    casts one shadow on each wall

Python 3 standard library only. Run from anywhere: the files land beside this script.
"""
import base64
import json
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
FLOAT, UNSIGNED_INT = 5126, 5125


def quad(corners, normal):
    """Two counter-clockwise triangles (seen from the side `normal` points to)."""
    return [(c, normal) for c in corners], [0, 1, 2, 0, 2, 3]


def horizontal_quad(half, y):
    # Counter-clockwise seen from above (+Y): x then -z.
    return quad([(-half, y, half), (half, y, half), (half, y, -half), (-half, y, -half)], (0, 1, 0))


def box(half_x, height, half_z):
    """An axis-aligned box standing on y = 0, its six faces outward."""
    x, z, h = half_x, half_z, height
    faces = [
        ([(-x, 0, z), (x, 0, z), (x, h, z), (-x, h, z)], (0, 0, 1)),
        ([(x, 0, -z), (-x, 0, -z), (-x, h, -z), (x, h, -z)], (0, 0, -1)),
        ([(x, 0, z), (x, 0, -z), (x, h, -z), (x, h, z)], (1, 0, 0)),
        ([(-x, 0, -z), (-x, 0, z), (-x, h, z), (-x, h, -z)], (-1, 0, 0)),
        ([(-x, h, z), (x, h, z), (x, h, -z), (-x, h, -z)], (0, 1, 0)),
        ([(-x, 0, -z), (x, 0, -z), (x, 0, z), (-x, 0, z)], (0, -1, 0)),
    ]
    vertices, indices = [], []
    for corners, normal in faces:
        face_vertices, face_indices = quad(corners, normal)
        indices += [len(vertices) + i for i in face_indices]
        vertices += face_vertices
    return vertices, indices


def cube(center, half, inward=False):
    """An axis-aligned cube's six faces, facing out (or in: the walls of a room)."""
    vertices, indices = [], []
    for axis in range(3):
        for sign in (1, -1):
            normal = [0, 0, 0]
            normal[axis] = sign
            # u, v span the face so that u x v = normal: counter-clockwise seen from outside.
            u, v = [0, 0, 0], [0, 0, 0]
            u[(axis + 1) % 3] = sign
            v[(axis + 2) % 3] = 1
            corners = []
            for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                corners.append(tuple(center[i] + half * (normal[i] + a * u[i] + b * v[i]) for i in range(3)))
            if inward:
                corners.reverse()
                normal = [-n for n in normal]
            face_vertices, face_indices = quad(corners, tuple(normal))
            indices += [len(vertices) + i for i in face_indices]
            vertices += face_vertices
    return vertices, indices


def write_gltf(name, meshes):
    data = bytearray()
    views, accessors, gltf_meshes, nodes = [], [], [], []

    def add(values, fmt, component, kind, count, bounds=None):
        while len(data) % 4:
            data.append(0)
        offset = len(data)
        data.extend(struct.pack("<" + fmt * len(values), *values))
        views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(data) - offset})
        accessor = {"bufferView": len(views) - 1, "componentType": component, "count": count, "type": kind}
        if bounds:
            accessor["min"], accessor["max"] = bounds
        accessors.append(accessor)
        return len(accessors) - 1

    for mesh_name, (vertices, indices) in meshes:
        positions = [c for position, _ in vertices for c in position]
        normals = [c for _, normal in vertices for c in normal]
        lows = [min(p[0][i] for p in vertices) for i in range(3)]
        highs = [max(p[0][i] for p in vertices) for i in range(3)]
        primitive = {
            "attributes": {
                "POSITION": add(positions, "f", FLOAT, "VEC3", len(vertices), (lows, highs)),
                "NORMAL": add(normals, "f", FLOAT, "VEC3", len(vertices)),
            },
            "indices": add(indices, "I", UNSIGNED_INT, "SCALAR", len(indices)),
            "material": 0,
        }
        gltf_meshes.append({"name": mesh_name, "primitives": [primitive]})
        nodes.append({"name": mesh_name, "mesh": len(gltf_meshes) - 1})

    gltf = {
        "asset": {"version": "2.0", "generator": "tests/data/shadow_models/make_shadow_models.py"},
        "scene": 0,
        "scenes": [{"nodes": list(range(len(nodes)))}],
        "nodes": nodes,
        "meshes": gltf_meshes,
        # Matte white: diffuse only, so a lit pixel's value is plain N.L.
        "materials": [{"name": "matte", "pbrMetallicRoughness": {"metallicFactor": 0.0, "roughnessFactor": 1.0}}],
        "buffers": [{"byteLength": len(data),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(data)).decode()}],
        "bufferViews": views,
        "accessors": accessors,
    }
    with open(os.path.join(HERE, name), "w") as f:
        f.write(json.dumps(gltf, indent=1) + "\n")


floor = ("floor", horizontal_quad(10.0, 0.0))
write_gltf("floor.gltf", [floor])
write_gltf("floor_quad.gltf", [floor, ("quad", horizontal_quad(0.5, 1.5))])
write_gltf("floor_pole.gltf", [floor, ("pole", box(0.1, 2.0, 0.1))])
occluders = []
for axis in range(3):
    for sign, side in ((1, "+"), (-1, "-")):
        center = tuple(1.2 * sign if i == axis else 0.0 for i in range(3))
        occluders.append(("occluder_" + "xyz"[axis] + side, cube(center, 0.25)))
write_gltf("point_box.gltf", [("room", cube((0, 0, 0), 3.0, inward=True))] + occluders)
