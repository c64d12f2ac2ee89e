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
// counts and the world-space bounds. mesh_primitives is build_meshes()' result.
void build_scene(const Context& ctx, const tinygltf::Model& model,
                 const std::vector<std::vector<uint32_t>>& mesh_primitives, Model& out);

} // namespace scene::gltf
