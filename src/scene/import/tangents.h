// Per-vertex tangents for normal mapping when a model has none (or they are recomputed).
#pragma once
#include <cstdint>
#include <vector>

#include "scene/model.h"

namespace scene::import {

// Texture-space basis convention (glTF, MikkTSpace): tangent.xyz points toward increasing U,
// bitangent = cross(normal, tangent.xyz) * tangent.w points toward image-up, which in glTF's
// top-left UV origin is toward DECREASING V.
//
// Fills Vertex::tangent for an indexed triangle list whose normals are set. UVs are read from
// set uv_set after the 2x3 texture transform (rows), so the basis matches what is sampled.
// Vertices shared by triangles of opposite handedness (mirrored UVs) are split: the function may
// append vertices and rewrite indices. Degenerate UVs give a unit tangent perpendicular to N.
void generate_tangents(std::vector<Vertex>& vertices, std::vector<uint32_t>& indices, uint32_t uv_set,
                       glm::vec3 uv_row0 = {1.0f, 0.0f, 0.0f}, glm::vec3 uv_row1 = {0.0f, 1.0f, 0.0f});

// A unit vector perpendicular to unit n (for bases that have no preferred direction).
glm::vec3 any_perpendicular(glm::vec3 n);

// The shaders build the tangent frame by Gram-Schmidt against N, which breaks when T is parallel
// to N: the default tangent of a primitive without a normal map on a +-X face, or a bad TANGENT
// in a file. Replaces every such tangent with any_perpendicular(N), keeping w.
void make_tangents_usable(std::vector<Vertex>& vertices);

} // namespace scene::import
