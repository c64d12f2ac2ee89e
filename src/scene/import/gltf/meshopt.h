// EXT_meshopt_compression and KHR_meshopt_compression (the same bitstream): a bufferView whose
// extension names a compressed byte range is decoded by libmeshoptimizer into a buffer of its
// own, and the view is pointed at it, so every later stage reads ordinary bufferView data.
// Fallback buffers (placeholders tagged `fallback: true`) are never read, by us or by tinygltf.
#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "scene/import/gltf/context.h"

namespace scene::gltf {

inline constexpr const char* MESHOPT_EXTENSIONS[] = {"EXT_meshopt_compression", "KHR_meshopt_compression"};

// True for a buffer whose EXT_ or KHR_meshopt_compression extension says `fallback: true`.
bool is_meshopt_fallback(const nlohmann::json& buffer);

// The bufferView's meshopt extension name, or nullptr when it has none.
const char* meshopt_extension_name(const nlohmann::json& view);

enum class MeshoptMode { Attributes, Triangles, Indices };
enum class MeshoptFilter { None, Octahedral, Quaternion, Exponential };

struct MeshoptView {
    size_t view = 0;   // the bufferView that receives the decoded bytes
    std::string path;  // "bufferViews[3].extensions.EXT_meshopt_compression"
    size_t buffer = 0; // where the compressed bytes are
    uint64_t offset = 0;
    uint64_t length = 0;
    uint64_t stride = 0;
    uint64_t count = 0;
    MeshoptMode mode = MeshoptMode::Attributes;
    MeshoptFilter filter = MeshoptFilter::None;
};

struct MeshoptPlan {
    std::vector<MeshoptView> views;
    std::vector<size_t> fallback_buffers;
    std::optional<uint64_t> glb_bin_length; // buffer 0's byteLength when it is a GLB's BIN chunk
};

// Checks each compressed view against the extension's rules (mode, filter, byteStride, count,
// the parent view's byteLength and byteStride) and the decoded bytes, with the buffers that are
// read, against max_total_bytes; nothing is allocated. Runs after check_document, which has
// checked the types, indices and byte ranges. Throws InputError.
MeshoptPlan plan_meshopt(const Context& ctx, const nlohmann::json& doc, uint64_t max_total_bytes);

// The JSON text tinygltf is to parse when the loader edits the document (fallback buffers, Draco
// indices): each fallback buffer replaced by a one-byte data: URI, since tinygltf would copy a
// GLB's BIN chunk into a uri-less buffer, or fail on a .gltf. A GLB is then parsed as this text
// alone, so its BIN buffer is replaced too, and decode_meshopt attaches the chunk.
std::string json_with_placeholder_buffers(nlohmann::json doc, const MeshoptPlan& plan);

// Attaches glb_bin (empty when tinygltf parsed the GLB itself) to buffer 0, drops
// the fallback buffers' placeholder bytes, and decodes every planned view into a new buffer of
// `model`, pointing the view at it. Throws InputError for data that does not decode.
void decode_meshopt(const Context& ctx, const MeshoptPlan& plan, std::span<const uint8_t> glb_bin,
                    tinygltf::Model& model);

} // namespace scene::gltf
