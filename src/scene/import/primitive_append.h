// Appending a finished triangle list to a Model: shared by the glTF and OBJ loaders.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "scene/import/context.h"
#include "scene/model.h"

namespace scene::import {

// Appends vertices and indices (indices relative to vertices) to out's shared arrays, fills
// prim's ranges and object-space bounds, and returns the new primitive's index. Fails with
// `path` when the model would outgrow what 32-bit draws can address.
uint32_t append_primitive(const Context& ctx, const std::string& path, Primitive prim,
                          const std::vector<Vertex>& vertices, const std::vector<uint32_t>& indices,
                          Model& out);

} // namespace scene::import
