// Everything that touches bytes outside the JSON: reading files with a size cap, the GLB
// container, URIs (percent-decoding, data: URIs, containment in the model's folder) and the
// file system tinygltf is allowed to see.
#pragma once
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <tiny_gltf.h>

#include "scene/gltf_context.h"

namespace scene::gltf {

// The whole file, or nullopt when it cannot be opened or is not a regular file. Throws when it holds
// more than max_bytes. With a `folder` (a model's folder; empty: anywhere) the file must lie in it
// once links are resolved, checked on the open descriptor that is then read, so a link swapped in
// between changes nothing; else it throws "'NAME' points outside the model's folder (...)".
// A model's own files: read_file(ctx, path, *resolve_uri(dir, uri, allow), max, allow ? "" : dir).
std::optional<std::vector<uint8_t>> read_file(const Context& ctx, const std::string& json_path,
                                              const std::filesystem::path& path, uint64_t max_bytes,
                                              const std::filesystem::path& folder = {});

bool is_glb(std::span<const uint8_t> bytes);

struct GlbChunks {
    std::string_view json;
    size_t total_length = 0; // the header's length: what tinygltf may read
    std::optional<size_t> bin_length;
    std::span<const uint8_t> bin; // the BIN chunk's bytes, when there is one
};

// Checks the header and walks the chunk table; every length is checked against the file.
GlbChunks split_glb(const Context& ctx, std::span<const uint8_t> bytes);

// RFC 3986 percent-decoding; nullopt for a '%' not followed by two hex digits.
std::optional<std::string> percent_decode(std::string_view uri);

bool is_data_uri(std::string_view uri);

// The payload of a base64 data: URI; nullopt when it is not base64 or not well formed.
std::optional<std::vector<uint8_t>> decode_data_uri(std::string_view uri);

// Where a relative (already decoded) URI points. nullopt when it is absolute, climbs out of
// model_dir (".."), or resolves out of it through a symbolic link (both paths with their links
// resolved, so a model folder reached through a link works), unless allow_external.
std::optional<std::filesystem::path> resolve_uri(const std::filesystem::path& model_dir,
                                                 const std::string& decoded, bool allow_external);

// The only files tinygltf may open: buffer files the loader has already vetted, keyed by the
// string tinygltf asks for. Everything else "does not exist". Each is read as read_file reads
// it, checked to lie in `folder` (empty: anywhere) on the open descriptor.
class VettedFiles {
public:
    explicit VettedFiles(std::filesystem::path folder);
    void add(const std::string& raw_uri, const std::filesystem::path& path, uint64_t size);
    tinygltf::FsCallbacks callbacks();

private:
    struct Entry {
        std::filesystem::path path;
        uint64_t size = 0;
    };
    static bool file_exists(const std::string& key, void* self);
    static std::string expand_path(const std::string& key, void* self);
    static bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& key,
                                void* self);
    static bool write_whole_file(std::string* err, const std::string& key,
                                 const std::vector<unsigned char>& data, void* self);
    std::filesystem::path folder_;
    std::map<std::string, Entry> files_;
};

} // namespace scene::gltf
