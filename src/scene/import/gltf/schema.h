// The JSON pre-pass: before tinygltf sees a document, check every property the loader (or
// tinygltf) reads for its type, every index for its range, and every URI for containment.
// tinygltf 2.7.0 ignores wrong types and crashes on some inputs (shared/corpus/MANIFEST.tsv).
#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

#include "scene/import/gltf/context.h"
#include "scene/import/gltf/files.h"

namespace scene::gltf {

struct DocumentSource {
    const import::ModelFolder& folder;    // where buffer and image URIs must point
    std::optional<size_t> glb_bin_length; // set for a .glb with a BIN chunk
    bool is_glb = false;
    uint64_t max_total_bytes = 0;
    uint32_t max_nodes = 0;
};

// Throws InputError for the first problem; registers the external buffer files tinygltf may read.
// Returns each image's uri as written (tinygltf drops data: URIs of images it does not decode).
std::vector<std::string> check_document(const Context& ctx, const nlohmann::json& doc,
                                        const DocumentSource& source, VettedFiles& files);

// Extensions this loader implements; any other in extensionsRequired makes the file unloadable.
bool is_supported_extension(const std::string& name);

} // namespace scene::gltf
