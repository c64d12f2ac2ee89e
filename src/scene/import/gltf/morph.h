// glTF morph targets -> scene::MorphTargets, and every morphed node's rest weights. The targets'
// attributes and counts were checked by rules.cpp before this reads them.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include <tiny_gltf.h>

#include "scene/import/gltf/context.h"
#include "scene/model.h"

namespace scene::gltf {

// The deltas of a primitive's targets for its `vertex_count` vertices (sparse accessors
// substituted, non-finite values rejected); nullopt without targets. `budget` is what the
// model's deltas may still take, in bytes: several targets may name one small accessor, so their
// total is checked before anything is allocated.
std::optional<MorphTargets> read_morph_targets(const Context& ctx, const tinygltf::Model& model,
                                               const tinygltf::Primitive& prim, const std::string& path,
                                               uint32_t vertex_count, uint64_t& budget);

// The deltas of the vertices a split makes: new vertex i is old vertex old_of_new[i] (the flat
// normals of a primitive without NORMAL give each triangle its own vertices).
void remap_morph_targets(MorphTargets& targets, const std::vector<uint32_t>& old_of_new);

// After build_scene: gives every node with a morphed mesh its slice of rig.rest_weights
// (node.weights, else mesh.weights, else zeros) and grows out.bounds to the rest weights' shape.
void build_morph_weights(const tinygltf::Model& model, Model& out);

} // namespace scene::gltf
