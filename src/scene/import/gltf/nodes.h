// The node hierarchy of the chosen scene -> draws, lights and cameras in world space.
#pragma once
#include <cstdint>
#include <vector>

#include <tiny_gltf.h>

#include "scene/import/gltf/context.h"
#include "scene/model.h"

namespace scene::gltf {

// Checks the hierarchy (no cycles, at most one parent, scene roots are roots), walks it with an
// explicit stack (depth is unbounded in legal files), fills draws, lights, cameras, node and mesh
// counts and the world-space bounds. mesh_primitives is build_meshes()' result. Fails once the
// draws come to more than max_drawn_vertices (LoadLimits), before they are all made.
void build_scene(const Context& ctx, const tinygltf::Model& model,
                 const std::vector<std::vector<uint32_t>>& mesh_primitives, uint64_t max_drawn_vertices,
                 Model& out);

} // namespace scene::gltf
