// Everything that touches bytes outside the JSON: reading files with a size cap, the GLB
// container, URIs (percent-decoding, data: URIs), the model's folder that its files must lie in,
// and the file system tinygltf is allowed to see.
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
// more than max_bytes. For a file the user named (the model itself); the files a model names are
// read through ModelFolder.
std::optional<std::vector<uint8_t>> read_file(const Context& ctx, const std::string& json_path,
                                              const std::filesystem::path& path, uint64_t max_bytes);

// The folder a model's own files (buffers, images, MTL files and their maps) must lie in, unless
// allow_external. Every such file is found with resolve and read with read or read_prefix, which
// check containment again on the open descriptor that is then read, so a link swapped in between
// changes nothing.
class ModelFolder {
public:
    ModelFolder(std::filesystem::path dir, bool allow_external);
    // The folder a model file lies in ("." for a bare file name).
    static ModelFolder of(const std::filesystem::path& model_file, bool allow_external);

    // Where a relative (already decoded) URI points. nullopt when it is absolute, climbs out of
    // the folder (".."), or resolves out of it through a symbolic link (both paths with their
    // links resolved, so a model folder reached through a link works), unless allow_external.
    std::optional<std::filesystem::path> resolve(const std::string& decoded) const;

    // read_file of a path resolve gave; throws "'NAME' points outside the model's folder (...)"
    // when the opened file lies outside the folder.
    std::optional<std::vector<uint8_t>> read(const Context& ctx, const std::string& json_path,
                                             const std::filesystem::path& path, uint64_t max_bytes) const;

    // The first `length` bytes of a path resolve gave, into `out`. Never throws (tinygltf calls it):
    // false, with `err` saying why, when the file cannot be opened or read, is shorter, or lies outside.
    bool read_prefix(const std::filesystem::path& path, uint64_t length, std::vector<unsigned char>& out,
                     std::string& err) const;

private:
    std::filesystem::path dir_;
    std::filesystem::path contained_in_; // what the open file is checked against; empty: anywhere
    bool allow_external_;
};

// "'NAME' points outside the model's folder (allow with --allow-external-uris)".
std::string outside_folder_message(const std::string& name);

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

// The only files tinygltf may open: buffer files the loader has already vetted, keyed by the
// string tinygltf asks for. Everything else "does not exist". Each is read through the folder.
class VettedFiles {
public:
    explicit VettedFiles(const ModelFolder& folder);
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
    const ModelFolder& folder_;
    std::map<std::string, Entry> files_;
};

} // namespace scene::gltf
