// The glTF bytes outside the JSON: the GLB container, URIs (percent-decoding, data: URIs) and the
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

#include <nlohmann/json_fwd.hpp>
#include <tiny_gltf.h>

#include "scene/import/gltf/context.h"
#include "scene/import/model_folder.h"

namespace scene::gltf {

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

// Replaces every image's data: URI in `doc` with a one-byte placeholder and says whether there
// was one. The images are fetched and decoded later from the URIs as written (check_document
// returns them), so tinygltf need not decode them: it would refuse the whole file over an image
// whose base64 is bad, where an undecodable image is only a warning.
bool detach_embedded_images(nlohmann::json& doc);

// The only files tinygltf may open: buffer files the loader has already vetted, keyed by the
// string tinygltf asks for. Everything else "does not exist". Each is read through the folder.
class VettedFiles {
public:
    explicit VettedFiles(const import::ModelFolder& folder);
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
    const import::ModelFolder& folder_;
    std::map<std::string, Entry> files_;
};

} // namespace scene::gltf
