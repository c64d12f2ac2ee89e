// KHR_draco_mesh_compression: each compressed primitive is decoded once (libdraco) and the model is
// rewritten so that the later stages see plain accessors. Per the extension, a loader that decodes
// Draco ignores the bufferViews of the primitive's accessors (they are the uncompressed fallback,
// usually absent) and reads the decoded geometry instead.
#pragma once
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "scene/import/gltf/context.h"

namespace scene::gltf {

inline constexpr const char* DRACO_EXTENSION = "KHR_draco_mesh_compression";

// The "indices" of Draco primitives, taken out of the JSON before tinygltf parses it: tinygltf
// 2.7.0 refuses an indices accessor without a bufferView, which is how Draco files write them.
struct DetachedIndices {
    size_t mesh;
    size_t primitive;
    int accessor;
};

// Removes "indices" from each primitive of `doc` that has the extension (after check_document,
// so every such value is a valid accessor index) and returns what it removed.
std::vector<DetachedIndices> detach_draco_indices(nlohmann::json& doc);

// Puts the detached indices back into the parsed model.
void restore_draco_indices(tinygltf::Model& model, const std::vector<DetachedIndices>& detached);

// Decodes every primitive that has the extension and points it at NEW accessors, in one new
// buffer, holding the decoded data in each original accessor's componentType (an accessor shared
// with another primitive is left as it is). Only triangle meshes; the decoded vertex and index
// counts must equal the accessors'; the decoded bytes and the model's buffers together stay
// within max_bytes, checked before anything is allocated from the counts. Throws InputError.
void decode_draco_primitives(const Context& ctx, tinygltf::Model& model, uint64_t max_bytes);

} // namespace scene::gltf
