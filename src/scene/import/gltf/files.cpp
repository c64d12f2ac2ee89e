#include "scene/import/gltf/files.h"

#include <nlohmann/json.hpp>

namespace scene::gltf {

namespace {

constexpr uint32_t GLB_MAGIC = 0x46546C67; // "glTF"
constexpr uint32_t GLB_CHUNK_JSON = 0x4E4F534A;
constexpr uint32_t GLB_CHUNK_BIN = 0x004E4942;
constexpr size_t GLB_HEADER_SIZE = 12;
constexpr size_t GLB_CHUNK_HEADER_SIZE = 8;

uint32_t read_u32_le(std::span<const uint8_t> bytes, size_t offset) {
    return uint32_t(bytes[offset]) | uint32_t(bytes[offset + 1]) << 8 | uint32_t(bytes[offset + 2]) << 16 |
           uint32_t(bytes[offset + 3]) << 24;
}

int hex_value(char c) {
    if (c >= '0' && c <= '9') {
        return c - '0';
    }
    if (c >= 'a' && c <= 'f') {
        return c - 'a' + 10;
    }
    if (c >= 'A' && c <= 'F') {
        return c - 'A' + 10;
    }
    return -1;
}

int base64_value(char c) {
    if (c >= 'A' && c <= 'Z') {
        return c - 'A';
    }
    if (c >= 'a' && c <= 'z') {
        return c - 'a' + 26;
    }
    if (c >= '0' && c <= '9') {
        return c - '0' + 52;
    }
    if (c == '+') {
        return 62;
    }
    if (c == '/') {
        return 63;
    }
    return -1;
}

std::optional<std::vector<uint8_t>> decode_base64(std::string_view text) {
    while (!text.empty() && text.back() == '=') {
        text.remove_suffix(1);
    }
    if (text.size() % 4 == 1) {
        return std::nullopt;
    }
    std::vector<uint8_t> out;
    out.reserve(text.size() / 4 * 3 + 2);
    uint32_t bits = 0;
    int bit_count = 0;
    for (char c : text) {
        int v = base64_value(c);
        if (v < 0) {
            return std::nullopt;
        }
        bits = (bits << 6) | uint32_t(v);
        bit_count += 6;
        if (bit_count >= 8) {
            bit_count -= 8;
            out.push_back(uint8_t(bits >> bit_count));
        }
    }
    return out;
}

} // namespace

bool is_glb(std::span<const uint8_t> bytes) {
    return bytes.size() >= 4 && read_u32_le(bytes, 0) == GLB_MAGIC;
}

GlbChunks split_glb(const Context& ctx, std::span<const uint8_t> bytes) {
    if (bytes.size() < GLB_HEADER_SIZE) {
        ctx.fail("GLB header",
                 "file is " + std::to_string(bytes.size()) + " bytes, shorter than the 12-byte header");
    }
    if (read_u32_le(bytes, 0) != GLB_MAGIC) {
        ctx.fail("GLB header", "magic is not 'glTF'");
    }
    uint32_t version = read_u32_le(bytes, 4);
    if (version != 2) {
        ctx.fail("GLB header", "version " + std::to_string(version) + " (only 2 is supported)");
    }
    size_t length = read_u32_le(bytes, 8);
    if (length > bytes.size()) {
        ctx.fail("GLB header", "length " + std::to_string(length) + " runs past the end of the file (" +
                                   std::to_string(bytes.size()) + " bytes)");
    }
    GlbChunks out;
    out.total_length = length;
    // All arithmetic below stays under `length` (< 2^32) in size_t, so it cannot overflow.
    size_t offset = GLB_HEADER_SIZE;
    for (size_t index = 0; offset < length; ++index) {
        std::string path = "GLB chunk " + std::to_string(index);
        if (length - offset < GLB_CHUNK_HEADER_SIZE) {
            ctx.fail(path, "chunk header runs past the end of the file");
        }
        size_t chunk_length = read_u32_le(bytes, offset);
        uint32_t chunk_type = read_u32_le(bytes, offset + 4);
        offset += GLB_CHUNK_HEADER_SIZE;
        if (chunk_length > length - offset) {
            ctx.fail(path, "chunk length " + std::to_string(chunk_length) + " runs past the end of the file");
        }
        if (index == 0 && chunk_type != GLB_CHUNK_JSON) {
            ctx.fail(path, "the first chunk is not JSON");
        }
        // The spec: chunks are padded to 4 bytes, one JSON chunk first, at most one BIN chunk
        // second; other chunk types are skipped.
        if (chunk_length % 4 != 0) {
            ctx.fail(path, "chunk length " + std::to_string(chunk_length) + " is not a multiple of 4");
        }
        if (index > 0 && chunk_type == GLB_CHUNK_JSON) {
            ctx.fail(path, "a second JSON chunk");
        }
        if (index > 1 && chunk_type == GLB_CHUNK_BIN) {
            ctx.fail(path, "a BIN chunk must be the second chunk");
        }
        if (index == 0) {
            out.json = std::string_view(reinterpret_cast<const char*>(bytes.data() + offset), chunk_length);
        } else if (index == 1 && chunk_type == GLB_CHUNK_BIN) {
            out.bin_length = chunk_length;
            out.bin = bytes.subspan(offset, chunk_length);
        }
        offset += chunk_length;
    }
    if (out.json.data() == nullptr) {
        ctx.fail("GLB header", "no JSON chunk");
    }
    return out;
}

std::optional<std::string> percent_decode(std::string_view uri) {
    std::string out;
    out.reserve(uri.size());
    for (size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] != '%') {
            out += uri[i];
            continue;
        }
        if (i + 2 >= uri.size()) {
            return std::nullopt;
        }
        int hi = hex_value(uri[i + 1]);
        int lo = hex_value(uri[i + 2]);
        if (hi < 0 || lo < 0) {
            return std::nullopt;
        }
        out += char(hi * 16 + lo);
        i += 2;
    }
    return out;
}

bool is_data_uri(std::string_view uri) {
    return uri.starts_with("data:");
}

bool detach_embedded_images(nlohmann::json& doc) {
    bool detached = false;
    if (!doc.contains("images") || !doc["images"].is_array())
        return false;
    for (nlohmann::json& image : doc["images"]) {
        if (image.is_object() && image.contains("uri") && image["uri"].is_string() &&
            is_data_uri(image["uri"].get_ref<const std::string&>())) {
            image["uri"] = "data:image/png;base64,AA=="; // tinygltf refuses an empty payload
            detached = true;
        }
    }
    return detached;
}

std::optional<std::vector<uint8_t>> decode_data_uri(std::string_view uri) {
    size_t comma = uri.find(',');
    if (!is_data_uri(uri) || comma == std::string_view::npos) {
        return std::nullopt;
    }
    std::string_view header = uri.substr(0, comma);
    if (!header.ends_with(";base64")) {
        return std::nullopt;
    }
    return decode_base64(uri.substr(comma + 1));
}

VettedFiles::VettedFiles(const import::ModelFolder& folder) : folder_(folder) {}

void VettedFiles::add(const std::string& raw_uri, const std::filesystem::path& path, uint64_t size) {
    // tinygltf asks for its own decoding of the URI, which also turns '+' into a space.
    std::string plus_as_space = raw_uri;
    for (char& c : plus_as_space) {
        if (c == '+') {
            c = ' ';
        }
    }
    if (std::optional<std::string> key = percent_decode(plus_as_space)) {
        files_[*key] = Entry{path, size};
    }
}

tinygltf::FsCallbacks VettedFiles::callbacks() {
    tinygltf::FsCallbacks out{};
    out.FileExists = &VettedFiles::file_exists;
    out.ExpandFilePath = &VettedFiles::expand_path;
    out.ReadWholeFile = &VettedFiles::read_whole_file;
    out.WriteWholeFile = &VettedFiles::write_whole_file;
    out.user_data = this;
    return out;
}

bool VettedFiles::file_exists(const std::string& key, void* self) {
    return static_cast<VettedFiles*>(self)->files_.contains(key);
}

std::string VettedFiles::expand_path(const std::string& key, void*) {
    return key; // no environment-variable or "~" expansion of untrusted strings
}

bool VettedFiles::read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& key,
                                  void* self) {
    const VettedFiles& vetted = *static_cast<VettedFiles*>(self);
    auto it = vetted.files_.find(key);
    if (it == vetted.files_.end()) {
        *err = "not a vetted file";
        return false;
    }
    // The pre-pass vetted the path; the file is opened and checked once more, as it is read.
    const Entry& entry = it->second;
    return vetted.folder_.read_prefix(entry.path, entry.size, *out, *err);
}

bool VettedFiles::write_whole_file(std::string* err, const std::string&, const std::vector<unsigned char>&,
                                   void*) {
    *err = "the loader never writes files";
    return false;
}

} // namespace scene::gltf
