// glTF skins -> scene::Skin and the vertices' skin attributes (the spec's "Skins" and its
// JOINTS_n / WEIGHTS_n attributes). rules.cpp has checked the attributes' formats, that JOINTS_n
// and WEIGHTS_n pair up, the inverseBindMatrices accessor (MAT4 float, a matrix per joint) and
// that a skinned node's primitives have JOINTS_0 and WEIGHTS_0; the schema pass that joints are nodes.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "scene/import/gltf/context.h"
#include "scene/import/load_options.h"
#include "scene/model.h"

namespace scene::gltf {

// The primitive's JOINTS_0/WEIGHTS_0 and JOINTS_1/WEIGHTS_1 (up to 8 influences), `count`
// vertices; empty without them. `influences` becomes 0, 4 or 8. Negative weights and all-zero
// weights fail; weights that do not sum to one are renormalised with one warning per primitive;
// an influence of weight zero gets joint 0 (its index is never checked or read). Non-zero
// weights in WEIGHTS_2 and above are dropped with a warning (the rest renormalised).
std::vector<SkinVertex> read_skin_vertices(Context& ctx, const tinygltf::Model& model,
                                           const tinygltf::Primitive& prim, size_t count,
                                           const std::string& attr_path, uint32_t& influences);

// The skin vertices of the triangle corners `indices` name, for a primitive whose vertices are
// split into one per corner (flat normals).
std::vector<SkinVertex> skin_vertices_at(const std::vector<SkinVertex>& skin, const std::vector<uint32_t>& indices);

// Appends a primitive's skin vertices (if any) to out.skin_vertices, parallel to out.vertices.
void append_skin_vertices(Model& out, uint32_t primitive, const std::vector<SkinVertex>& skin, uint32_t influences);

// Fills out.rig.skins (inverse bind matrices, joint bounds), marks the draws of skinned nodes
// (Draw::skin, identity world) and bounds the model again with the skins at rest. Runs after
// build_scene. Fails past limits.max_joints joints in a skin, or on a joint index past the skin's.
void build_skins(const Context& ctx, const tinygltf::Model& model, const LoadLimits& limits, Model& out);

} // namespace scene::gltf
