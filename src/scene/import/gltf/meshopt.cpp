#include "scene/import/gltf/meshopt.h"

#include <algorithm>
#include <array>
#include <limits>
#include <string_view>

#include <meshoptimizer.h>

namespace scene::gltf {

namespace {

using nlohmann::json;

constexpr std::array<std::string_view, 3> MODE_NAMES{"ATTRIBUTES", "TRIANGLES", "INDICES"};
constexpr std::array<std::string_view, 4> FILTER_NAMES{"NONE", "OCTAHEDRAL", "QUATERNION", "EXPONENTIAL"};

// The attribute bitstream's first byte: 0xa0 is version 0, the only one libmeshoptimizer 0.18
// decodes; KHR_meshopt_compression also allows version 1 (0xa1).
constexpr uint8_t ATTRIBUTE_HEADER_V1 = 0xa1;

// The extension object of `name` in obj.extensions, or nullptr.
const json* extension(const json& obj, const char* name) {
    auto ext = obj.find("extensions");
    if (ext == obj.end() || !ext->is_object()) {
        return nullptr;
    }
    auto it = ext->find(name);
    return it == ext->end() ? nullptr : &*it;
}

// Values whose types check_document has already checked.
uint64_t uint_or(const json& obj, const char* key, uint64_t fallback) {
    auto it = obj.find(key);
    return it == obj.end() ? fallback : it->get<uint64_t>();
}

std::string string_or(const json& obj, const char* key, const char* fallback) {
    auto it = obj.find(key);
    return it == obj.end() ? fallback : it->get<std::string>();
}

template <size_t N> std::string one_of(const std::array<std::string_view, N>& names) {
    std::string out;
    for (size_t i = 0; i < N; ++i) {
        out += (i == 0 ? "" : i + 1 == N ? " or " : ", ") + std::string(names[i]);
    }
    return out;
}

template <class Enum, size_t N>
Enum parse_name(const Context& ctx, const std::string& path, const std::string& value,
                const std::array<std::string_view, N>& names) {
    auto it = std::find(names.begin(), names.end(), value);
    if (it == names.end()) {
        ctx.fail(path, "'" + value + "' is not " + one_of(names));
    }
    return Enum(it - names.begin());
}

// The extension's rules on byteStride, count and filter for one mode (both extensions' READMEs,
// "JSON schema updates"); the decoders assume them.
void check_layout(const Context& ctx, const MeshoptView& v) {
    const std::string stride = "byteStride " + std::to_string(v.stride);
    if (v.count == 0) {
        ctx.fail(v.path + ".count", "must be at least 1");
    }
    if (v.mode == MeshoptMode::Attributes) {
        if (v.stride < 4 || v.stride > 256 || v.stride % 4 != 0) {
            ctx.fail(v.path + ".byteStride", stride + " is not a multiple of 4 in 4..256 (mode ATTRIBUTES)");
        }
    } else {
        const std::string mode(MODE_NAMES[size_t(v.mode)]);
        if (v.stride != 2 && v.stride != 4) {
            ctx.fail(v.path + ".byteStride", stride + " is not 2 or 4 (mode " + mode + ")");
        }
        if (v.filter != MeshoptFilter::None) {
            ctx.fail(v.path + ".filter", "mode " + mode + " takes no filter");
        }
        if (v.mode == MeshoptMode::Triangles && v.count % 3 != 0) {
            ctx.fail(v.path + ".count", std::to_string(v.count) + " is not a multiple of 3 (mode TRIANGLES)");
        }
    }
    switch (v.filter) {
    case MeshoptFilter::Octahedral:
        if (v.stride != 4 && v.stride != 8) {
            ctx.fail(v.path + ".byteStride", stride + " is not 4 or 8 (filter OCTAHEDRAL)");
        }
        break;
    case MeshoptFilter::Quaternion:
        if (v.stride != 8) {
            ctx.fail(v.path + ".byteStride", stride + " is not 8 (filter QUATERNION)");
        }
        break;
    default: // EXPONENTIAL needs a multiple of 4, which mode ATTRIBUTES already requires
        break;
    }
}

std::string decode_error(const MeshoptView& v, const std::vector<unsigned char>& source, int code) {
    if (v.mode == MeshoptMode::Attributes && !source.empty() && source[v.offset] == ATTRIBUTE_HEADER_V1) {
        return "attribute bitstream version 1 needs a newer libmeshoptimizer than 0.18";
    }
    return "the compressed data does not decode as mode " + std::string(MODE_NAMES[size_t(v.mode)]) +
           " (libmeshoptimizer error " + std::to_string(code) + ")";
}

} // namespace

bool is_meshopt_fallback(const json& buffer) {
    for (const char* name : MESHOPT_EXTENSIONS) {
        const json* ext = extension(buffer, name);
        if (ext != nullptr && ext->is_object() && ext->contains("fallback") && (*ext)["fallback"] == true) {
            return true;
        }
    }
    return false;
}

const char* meshopt_extension_name(const json& view) {
    for (const char* name : MESHOPT_EXTENSIONS) {
        if (extension(view, name) != nullptr) {
            return name;
        }
    }
    return nullptr;
}

MeshoptPlan plan_meshopt(const Context& ctx, const json& doc, uint64_t max_total_bytes) {
    MeshoptPlan plan;
    const json empty = json::array();
    const json& buffers = doc.contains("buffers") ? doc["buffers"] : empty;
    const json& views = doc.contains("bufferViews") ? doc["bufferViews"] : empty;
    // The decoded views are new memory; the buffers that are read count with them.
    uint64_t total = 0;
    for (size_t i = 0; i < buffers.size(); ++i) {
        if (is_meshopt_fallback(buffers[i])) {
            plan.fallback_buffers.push_back(i);
            continue;
        }
        uint64_t length = buffers[i]["byteLength"].get<uint64_t>();
        total += length;                   // check_document capped the sum
        if (!buffers[i].contains("uri")) { // only a GLB's BIN buffer may have none (check_document)
            plan.glb_bin_length = length;
        }
    }
    for (size_t i = 0; i < views.size(); ++i) {
        const char* name = meshopt_extension_name(views[i]);
        if (name == nullptr) {
            continue;
        }
        const json& ext = *extension(views[i], name);
        MeshoptView v;
        v.view = i;
        v.path = item("bufferViews", i) + ".extensions." + name;
        v.buffer = ext["buffer"].get<size_t>();
        v.offset = uint_or(ext, "byteOffset", 0);
        v.length = ext["byteLength"].get<uint64_t>();
        v.stride = ext["byteStride"].get<uint64_t>();
        v.count = ext["count"].get<uint64_t>();
        v.mode = parse_name<MeshoptMode>(ctx, v.path + ".mode", ext["mode"].get<std::string>(), MODE_NAMES);
        std::string filter = string_or(ext, "filter", "NONE");
        if (filter == "COLOR" && name == std::string_view("KHR_meshopt_compression")) {
            ctx.fail(v.path + ".filter", "'COLOR' needs a newer libmeshoptimizer than 0.18");
        }
        v.filter = parse_name<MeshoptFilter>(ctx, v.path + ".filter", filter, FILTER_NAMES);
        check_layout(ctx, v);

        const json& parent = views[i];
        uint64_t parent_stride = uint_or(parent, "byteStride", 0);
        if (name == std::string_view("EXT_meshopt_compression") && parent_stride != 0 &&
            parent_stride != v.stride) {
            ctx.fail(v.path + ".byteStride", std::to_string(v.stride) +
                                                 " differs from the bufferView's byteStride " +
                                                 std::to_string(parent_stride));
        }
        // A product that overflows 64 bits cannot equal byteLength (below 2^53, check_document).
        uint64_t decoded = 0;
        uint64_t parent_length = parent["byteLength"].get<uint64_t>();
        if (__builtin_mul_overflow(v.count, v.stride, &decoded) || decoded != parent_length) {
            ctx.fail(v.path, "count " + std::to_string(v.count) + " * byteStride " +
                                 std::to_string(v.stride) + " is not the bufferView's byteLength " +
                                 std::to_string(parent_length));
        }
        total += decoded;
        if (total > max_total_bytes) {
            ctx.fail(v.path, "decoding " + std::to_string(decoded) +
                                 " bytes takes the buffers and decoded views over the limit of " +
                                 std::to_string(max_total_bytes) + " bytes");
        }
        plan.views.push_back(std::move(v));
    }
    return plan;
}

std::string json_with_placeholder_buffers(json doc, const MeshoptPlan& plan) {
    // One byte, because tinygltf refuses an empty data: URI.
    const json placeholder = {{"byteLength", 1}, {"uri", "data:application/octet-stream;base64,AA=="}};
    for (size_t i : plan.fallback_buffers) {
        doc["buffers"][i] = placeholder;
    }
    if (plan.glb_bin_length) {
        doc["buffers"][0] = placeholder;
    }
    return doc.dump();
}

void decode_meshopt(const Context& ctx, const MeshoptPlan& plan, std::span<const uint8_t> glb_bin,
                    tinygltf::Model& model) {
    if (plan.glb_bin_length && !glb_bin.empty()) {
        // check_document checked that byteLength fits inside the chunk.
        model.buffers[0].data.assign(glb_bin.begin(), glb_bin.begin() + ptrdiff_t(*plan.glb_bin_length));
    }
    for (size_t i : plan.fallback_buffers) {
        model.buffers[i].data = {};
    }
    for (const MeshoptView& v : plan.views) {
        const std::vector<unsigned char>& source = model.buffers[v.buffer].data;
        if (v.offset + v.length > source.size()) { // tinygltf read byteLength bytes; this is a guard
            ctx.fail(v.path, "the compressed range runs past the end of buffer " + std::to_string(v.buffer));
        }
        const unsigned char* bytes = source.data() + v.offset;
        size_t count = size_t(v.count);
        size_t stride = size_t(v.stride);
        std::vector<unsigned char> decoded(count * stride); // plan_meshopt checked it against the limit
        int code = 0;
        switch (v.mode) {
        case MeshoptMode::Attributes:
            code = meshopt_decodeVertexBuffer(decoded.data(), count, stride, bytes, size_t(v.length));
            break;
        case MeshoptMode::Triangles:
            code = meshopt_decodeIndexBuffer(decoded.data(), count, stride, bytes, size_t(v.length));
            break;
        case MeshoptMode::Indices:
            code = meshopt_decodeIndexSequence(decoded.data(), count, stride, bytes, size_t(v.length));
            break;
        }
        if (code != 0) {
            ctx.fail(v.path, decode_error(v, source, code));
        }
        switch (v.filter) {
        case MeshoptFilter::None:
            break;
        case MeshoptFilter::Octahedral:
            meshopt_decodeFilterOct(decoded.data(), count, stride);
            break;
        case MeshoptFilter::Quaternion:
            meshopt_decodeFilterQuat(decoded.data(), count, stride);
            break;
        case MeshoptFilter::Exponential:
            meshopt_decodeFilterExp(decoded.data(), count, stride);
            break;
        }
        tinygltf::Buffer buffer;
        buffer.data = std::move(decoded);
        model.buffers.push_back(std::move(buffer)); // `source` is not used past this point
        tinygltf::BufferView& view = model.bufferViews[v.view];
        view.buffer = int(model.buffers.size() - 1);
        view.byteOffset = 0;
    }
}

} // namespace scene::gltf
