// glTF meshes -> scene::Primitive triangle lists in the model's shared vertex and index arrays.
#pragma once
#include <cstdint>
#include <vector>

#include <tiny_gltf.h>

#include "scene/import/gltf/context.h"
#include "scene/import/load_options.h"
#include "scene/model.h"

namespace scene::gltf {

// For each glTF mesh, the indices into out.primitives of its triangle primitives (POINTS and
// LINES primitives are skipped, with one warning for the file). Needs out.materials built;
// appends a default material when a primitive has none. Adds tangent time to tangents_ms.
std::vector<std::vector<uint32_t>> build_meshes(Context& ctx, const tinygltf::Model& model,
                                                const LoadOptions& options, Model& out, double& tangents_ms);

} // namespace scene::gltf
