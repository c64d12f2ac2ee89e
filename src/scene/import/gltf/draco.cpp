#include "scene/import/gltf/draco.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <new>
#include <optional>

#include <draco/compression/mesh/mesh_edgebreaker_decoder.h>
#include <draco/compression/mesh/mesh_sequential_decoder.h>
#include <draco/compression/point_cloud/point_cloud_decoder.h>
#include <draco/core/varint_decoding.h>
#include <draco/metadata/metadata_decoder.h>

#include "base/allocation_budget.h"
#include "scene/import/gltf/accessor.h"

namespace scene::gltf {

namespace {

constexpr int MODE_TRIANGLES = 4;

// The glTF componentType that holds a Draco data type as it is; 0 for the types glTF lacks
// (64-bit, INT32, bool), which no glTF attribute can come from.
int gltf_type_of(draco::DataType type) {
    switch (type) {
    case draco::DT_INT8:
        return TINYGLTF_COMPONENT_TYPE_BYTE;
    case draco::DT_UINT8:
        return TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    case draco::DT_INT16:
        return TINYGLTF_COMPONENT_TYPE_SHORT;
    case draco::DT_UINT16:
        return TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    case draco::DT_UINT32:
        return TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    case draco::DT_FLOAT32:
        return TINYGLTF_COMPONENT_TYPE_FLOAT;
    default:
        return 0;
    }
}

// Largest value of an integer componentType (the normalized mapping divides by it).
double integer_max(int component_type) {
    switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
        return 127.0;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return 255.0;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
        return 32767.0;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return 65535.0;
    default: // UNSIGNED_INT
        return 4294967295.0;
    }
}

template <class T> void store(uint8_t* out, T value) {
    std::memcpy(out, &value, sizeof(T));
}

// Writes `value` as one component of component_type: normalized integers by the glTF mapping
// (rounded, clamped to the type's range), plain integers only when exact. False when the type
// cannot hold the value.
bool encode_component(double value, int component_type, bool normalized, uint8_t* out) {
    if (!std::isfinite(value)) {
        return false;
    }
    if (component_type == TINYGLTF_COMPONENT_TYPE_FLOAT) {
        store(out, float(value));
        return true;
    }
    double max = integer_max(component_type);
    bool is_signed =
        component_type == TINYGLTF_COMPONENT_TYPE_BYTE || component_type == TINYGLTF_COMPONENT_TYPE_SHORT;
    double min = is_signed ? -max : 0.0;
    if (normalized) {
        value = std::clamp(std::round(value * max), min, max);
    } else if (value != std::floor(value) || value < (is_signed ? -max - 1.0 : 0.0) || value > max) {
        return false;
    }
    switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
        store(out, int8_t(value));
        break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        store(out, uint8_t(value));
        break;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
        store(out, int16_t(value));
        break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        store(out, uint16_t(value));
        break;
    default:
        store(out, uint32_t(value));
    }
    return true;
}

std::string one_line(std::string text) {
    std::replace(text.begin(), text.end(), '\n', ' ');
    return text.empty() ? "no reason given" : text;
}

// What libdraco may allocate while it decodes one primitive. Real files need 40-64 KiB for a
// small mesh and 6.4 times the decoded bytes for the helmet; each attribute stream (and the
// connectivity) may have a symbol table of up to 4 MiB (2^20 entries). libdraco sizes some tables
// from counts in the data before reading the data they count (a texture-coordinate attribute's
// orientations: up to 2^31 bits, filled bit by bit from a stream that ran out: 4.7 s from 1 KB),
// and its work follows what it allocates, so this bounds the work by what the accessors declare.
constexpr uint64_t DECODE_BYTES_PER_STREAM = 4ull << 20;
constexpr uint64_t DECODE_BYTES_PER_DECODED_BYTE = 32;

// One attribute of the extension: its name, the primitive's accessor it fills, its Draco id and,
// once decoded, its values.
struct MappedAttribute {
    std::string name;
    int accessor;
    double id;
    const draco::PointAttribute* source = nullptr;
};

// What a Draco mesh's header declares. libdraco sizes its tables from these counts before it has
// read the data they describe, so they are checked against the accessors and the byte limit first.
struct DeclaredCounts {
    int method = 0; // draco::MESH_SEQUENTIAL_ENCODING or MESH_EDGEBREAKER_ENCODING
    uint32_t faces = 0;
    std::optional<uint32_t> points; // the sequential encoding's; edgebreaker's follow from its data
};

// Decodes the primitives one at a time into one growing buffer, which becomes the model's last.
class DracoStage {
public:
    DracoStage(const Context& ctx, tinygltf::Model& model, uint64_t max_bytes)
        : ctx_(ctx), model_(model), max_bytes_(max_bytes), buffer_index_(int(model.buffers.size())) {
        for (const tinygltf::Buffer& buffer : model.buffers) {
            used_bytes_ += buffer.data.size();
        }
    }

    void decode(tinygltf::Primitive& prim, const std::string& path) {
        std::string ext_path = path + ".extensions." + DRACO_EXTENSION;
        if (prim.mode != -1 && prim.mode != MODE_TRIANGLES) {
            ctx_.fail(path + ".mode", "mode " + std::to_string(prim.mode) + " with " + DRACO_EXTENSION +
                                          ": only TRIANGLES (4) is supported");
        }
        const tinygltf::Value& ext = prim.extensions.at(DRACO_EXTENSION);
        std::vector<MappedAttribute> attributes = map_attributes(prim, ext.Get("attributes"), path);
        draco::DecoderBuffer in = compressed_bytes(ext, ext_path);
        DeclaredCounts declared = read_header(in, ext_path);

        tinygltf::Accessor indices;
        if (prim.indices >= 0) {
            indices = model_.accessors[size_t(prim.indices)];
        } else {
            // Without an indices accessor the decoded faces still define the triangles.
            indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
            indices.type = TINYGLTF_TYPE_SCALAR;
            indices.count = uint64_t(declared.faces) * 3;
        }
        check_counts(prim, attributes, declared, path);
        // Every accessor's count now is what decoding must give (checked again after), so these are
        // the bytes the buffer will grow by. Counts come from JSON (< 2^53), so only the sum can wrap.
        uint64_t needed = aligned(indices.count * component_size(indices.componentType));
        for (const MappedAttribute& a : attributes) {
            const tinygltf::Accessor& acc = model_.accessors[size_t(a.accessor)];
            if (__builtin_add_overflow(needed, aligned(element_size(acc) * acc.count), &needed)) {
                needed = std::numeric_limits<uint64_t>::max();
            }
        }
        if (used_bytes_ > max_bytes_ || needed > max_bytes_ - used_bytes_) {
            std::string amount =
                needed == std::numeric_limits<uint64_t>::max() ? "more than 2^64" : std::to_string(needed);
            ctx_.fail(ext_path, "the decoded data (" + amount + " bytes) takes the model past the limit of " +
                                    std::to_string(max_bytes_) + " bytes");
        }
        used_bytes_ += needed;

        std::unique_ptr<draco::Mesh> mesh = decode_mesh(in, declared.method, needed, attributes.size(), ext_path);
        declared.faces = mesh->num_faces();
        declared.points = mesh->num_points();
        check_counts(prim, attributes, declared, path);
        for (MappedAttribute& a : attributes) {
            a.source = decoded_attribute(*mesh, a, ext_path + ".attributes." + a.name);
        }
        for (const MappedAttribute& a : attributes) {
            tinygltf::Accessor out = model_.accessors[size_t(a.accessor)];
            uint8_t* dst = add_view(out, element_size(out) * out.count);
            write_attribute(*a.source, out, mesh->num_points(), dst, path + ".attributes." + a.name);
            if (!out.minValues.empty() && !out.maxValues.empty()) {
                // The file's min/max describe the values before Draco quantised them; the new
                // accessor holds the decoded ones, so the spec's bounds check compares like with like.
                set_bounds_from_data(out, dst);
            }
            prim.attributes[a.name] = add_accessor(std::move(out));
        }
        uint8_t* dst = add_view(indices, indices.count * component_size(indices.componentType));
        write_indices(*mesh, indices, dst, path + ".indices");
        prim.indices = add_accessor(std::move(indices));
    }

    // Hands the decoded bytes to the model (the new views already name this buffer's index).
    void finish() {
        if (views_added_) {
            tinygltf::Buffer buffer;
            buffer.name = "decoded Draco geometry";
            buffer.data = std::move(data_);
            model_.buffers.push_back(std::move(buffer));
        }
    }

private:
    static uint64_t aligned(uint64_t bytes) { return (bytes + 3) & ~uint64_t(3); }
    // min and max of the tightly packed elements at `data`, as stored (before normalization).
    static void set_bounds_from_data(tinygltf::Accessor& acc, const uint8_t* data) {
        size_t n = size_t(component_count(acc.type));
        uint64_t size = component_size(acc.componentType);
        acc.minValues.assign(n, std::numeric_limits<double>::infinity());
        acc.maxValues.assign(n, -std::numeric_limits<double>::infinity());
        for (size_t i = 0; i < acc.count * n; ++i) {
            double v = decode_component(data + i * size, acc.componentType, false);
            acc.minValues[i % n] = std::min(acc.minValues[i % n], v);
            acc.maxValues[i % n] = std::max(acc.maxValues[i % n], v);
        }
    }
    static uint64_t element_size(const tinygltf::Accessor& acc) {
        return component_size(acc.componentType) * uint64_t(component_count(acc.type));
    }

    // The extension's attribute names, each one of the primitive's (the extension's are a subset).
    std::vector<MappedAttribute> map_attributes(const tinygltf::Primitive& prim, const tinygltf::Value& ids,
                                                const std::string& path) {
        std::vector<MappedAttribute> out;
        for (const std::string& name : ids.Keys()) {
            auto it = prim.attributes.find(name);
            if (it == prim.attributes.end()) {
                ctx_.fail(path + ".extensions." + DRACO_EXTENSION + ".attributes." + name,
                          "the primitive has no " + name +
                              " attribute (the extension's attributes must be a subset of the primitive's)");
            }
            // A non-negative integer below 2^53 (the JSON pre-pass).
            out.push_back({name, it->second, ids.Get(name).GetNumberAsDouble()});
        }
        return out;
    }

    draco::DecoderBuffer compressed_bytes(const tinygltf::Value& ext, const std::string& ext_path) {
        // The JSON pre-pass made bufferView a valid index and tinygltf loaded its buffer.
        int view_index = ext.Get("bufferView").GetNumberAsInt();
        const tinygltf::BufferView& view = model_.bufferViews[size_t(view_index)];
        const std::vector<unsigned char>& bytes = model_.buffers[size_t(view.buffer)].data;
        if (view.byteOffset > bytes.size() || view.byteLength > bytes.size() - view.byteOffset) {
            ctx_.fail(ext_path + ".bufferView",
                      "bufferView " + std::to_string(view_index) + " runs past the end of buffer " +
                          std::to_string(view.buffer) + " (" + std::to_string(bytes.size()) + " bytes)");
        }
        draco::DecoderBuffer in;
        in.Init(reinterpret_cast<const char*>(bytes.data() + view.byteOffset), view.byteLength);
        return in;
    }

    // Reads the header and the first connectivity fields of a copy of `in` (Draco bitstream 2.2,
    // the version the extension is written against).
    DeclaredCounts read_header(draco::DecoderBuffer in, const std::string& ext_path) {
        draco::DracoHeader header;
        draco::Status status = draco::PointCloudDecoder::DecodeHeader(&in, &header);
        if (!status.ok()) {
            ctx_.fail(ext_path, "not Draco data: " + one_line(status.error_msg_string()));
        }
        if (header.encoder_type != draco::TRIANGULAR_MESH) {
            ctx_.fail(ext_path, "the Draco data is a point cloud, not a triangle mesh");
        }
        if (header.version_major != 2 || header.version_minor != 2) {
            ctx_.fail(ext_path, "Draco bitstream version " + std::to_string(header.version_major) + "." +
                                    std::to_string(header.version_minor) + " (" + DRACO_EXTENSION +
                                    " uses 2.2)");
        }
        in.set_bitstream_version(DRACO_BITSTREAM_VERSION(2, 2));
        draco::GeometryMetadata metadata;
        bool ok = (header.flags & METADATA_FLAG_MASK) == 0 ||
                  draco::MetadataDecoder().DecodeGeometryMetadata(&in, &metadata);
        DeclaredCounts out;
        out.method = header.encoder_method;
        if (header.encoder_method == draco::MESH_SEQUENTIAL_ENCODING) {
            uint32_t points = 0;
            ok = ok && draco::DecodeVarint(&out.faces, &in) && draco::DecodeVarint(&points, &in);
            out.points = points;
        } else if (header.encoder_method == draco::MESH_EDGEBREAKER_ENCODING) {
            uint8_t traversal = 0;
            uint32_t vertices = 0;
            ok = ok && in.Decode(&traversal) && draco::DecodeVarint(&vertices, &in) &&
                 draco::DecodeVarint(&out.faces, &in);
        } else {
            ctx_.fail(ext_path, "unknown Draco encoding method " + std::to_string(header.encoder_method));
        }
        if (!ok) {
            ctx_.fail(ext_path, "the Draco header is cut short");
        }
        return out;
    }

    // The accessors' counts against the declared (or decoded) ones.
    void check_counts(const tinygltf::Primitive& prim, const std::vector<MappedAttribute>& attributes,
                      const DeclaredCounts& counts, const std::string& path) {
        uint64_t index_count = uint64_t(counts.faces) * 3;
        if (prim.indices >= 0 && model_.accessors[size_t(prim.indices)].count != index_count) {
            ctx_.fail(path + ".indices", "accessor " + std::to_string(prim.indices) + " has count " +
                                             std::to_string(model_.accessors[size_t(prim.indices)].count) +
                                             " but the Draco data decodes to " +
                                             std::to_string(counts.faces) + " triangles (" +
                                             std::to_string(index_count) + " indices)");
        }
        for (const MappedAttribute& a : attributes) {
            const tinygltf::Accessor& acc = model_.accessors[size_t(a.accessor)];
            if (counts.points && acc.count != *counts.points) {
                ctx_.fail(path + ".attributes." + a.name, "accessor " + std::to_string(a.accessor) +
                                                              " has count " + std::to_string(acc.count) +
                                                              " but the Draco data decodes to " +
                                                              std::to_string(*counts.points) + " vertices");
            }
        }
    }

    // What draco::Decoder does, with libdraco's allocations bounded by the primitive's declared
    // decoded size (`needed` bytes over `streams` attributes).
    std::unique_ptr<draco::Mesh> decode_mesh(draco::DecoderBuffer& in, int method, uint64_t needed,
                                             uint64_t streams, const std::string& ext_path) {
        draco::MeshSequentialDecoder sequential;
        draco::MeshEdgebreakerDecoder edgebreaker;
        draco::MeshDecoder& decoder = method == draco::MESH_SEQUENTIAL_ENCODING
                                          ? static_cast<draco::MeshDecoder&>(sequential)
                                          : static_cast<draco::MeshDecoder&>(edgebreaker);
        auto mesh = std::make_unique<draco::Mesh>();
        uint64_t allowed = DECODE_BYTES_PER_STREAM * (streams + 1) + DECODE_BYTES_PER_DECODED_BYTE * needed;
        draco::Status status;
        uint64_t refused = 0;
        {
            base::AllocationBudget budget(allowed);
            try {
                status = decoder.Decode(draco::DecoderOptions(), &in, mesh.get());
            } catch (const std::bad_alloc&) {
            }
            refused = budget.refused_bytes();
        }
        if (refused != 0) {
            ctx_.fail(ext_path, "a count in the Draco data exceeds what it holds: libdraco asked for " +
                                    std::to_string(refused) + " bytes, past the " + std::to_string(allowed) +
                                    " that " + std::to_string(needed) + " decoded bytes allow");
        }
        if (!status.ok()) {
            ctx_.fail(ext_path, "Draco decoding failed: " + one_line(status.error_msg_string()));
        }
        return mesh;
    }

    const draco::PointAttribute* decoded_attribute(const draco::Mesh& mesh, const MappedAttribute& a,
                                                   const std::string& path) {
        // Ids above 32 bits exist nowhere.
        const draco::PointAttribute* source = a.id <= double(std::numeric_limits<uint32_t>::max())
                                                  ? mesh.GetAttributeByUniqueId(uint32_t(a.id))
                                                  : nullptr;
        if (source == nullptr) {
            ctx_.fail(path, "attribute id " + std::to_string(uint64_t(a.id)) + " is not in the Draco data");
        }
        const tinygltf::Accessor& acc = model_.accessors[size_t(a.accessor)];
        int source_type = gltf_type_of(source->data_type());
        if (source_type == 0) {
            ctx_.fail(path, "Draco data type " + std::to_string(int(source->data_type())) +
                                " has no glTF componentType");
        }
        if (source->num_components() != component_count(acc.type)) {
            ctx_.fail(path, "the Draco attribute has " + std::to_string(source->num_components()) +
                                " components but accessor " + std::to_string(a.accessor) + " has " +
                                std::to_string(component_count(acc.type)));
        }
        // The decoder's own tables, checked once here so that the per-vertex reads stay inside.
        uint64_t stored = uint64_t(source->byte_stride()) * source->size();
        bool mapped = source->is_mapping_identity() ? source->size() >= mesh.num_points()
                                                    : source->indices_map_size() >= mesh.num_points();
        uint64_t value_size = source->num_components() * component_size(source_type);
        if (!mapped || source->byte_offset() < 0 || uint64_t(source->byte_stride()) < value_size ||
            uint64_t(source->byte_offset()) + stored > source->buffer()->data_size()) {
            ctx_.fail(path, "the decoded Draco attribute is inconsistent");
        }
        return source;
    }

    // A new bufferView of `bytes` at the end of the decoded buffer, with `acc` pointed at it.
    uint8_t* add_view(tinygltf::Accessor& acc, uint64_t bytes) {
        size_t offset = size_t(aligned(data_.size()));
        data_.resize(offset + size_t(bytes));
        tinygltf::BufferView view;
        view.buffer = buffer_index_;
        view.byteOffset = offset;
        view.byteLength = size_t(bytes);
        model_.bufferViews.push_back(std::move(view));
        views_added_ = true;
        acc.bufferView = int(model_.bufferViews.size() - 1);
        acc.byteOffset = 0;
        acc.sparse.isSparse = false; // the extension's accessors have none; decoded data is whole
        return data_.data() + offset;
    }

    int add_accessor(tinygltf::Accessor acc) {
        model_.accessors.push_back(std::move(acc));
        return int(model_.accessors.size() - 1);
    }

    // The values in the accessor's componentType. The same type is copied as it is, so the
    // accessor's normalized flag says what it means (encoders do not always set Draco's);
    // another type goes through the value the Draco data stands for.
    void write_attribute(const draco::PointAttribute& source, const tinygltf::Accessor& acc, uint32_t points,
                         uint8_t* dst, const std::string& path) {
        int source_type = gltf_type_of(source.data_type());
        size_t components = source.num_components();
        size_t in_size = size_t(component_size(source_type));
        size_t out_size = size_t(component_size(acc.componentType));
        for (uint32_t p = 0; p < points; ++p) {
            draco::AttributeValueIndex value = source.mapped_index(draco::PointIndex(p));
            if (value.value() >= source.size()) {
                ctx_.fail(path, "the Draco data maps vertex " + std::to_string(p) + " to a missing value");
            }
            const uint8_t* src = source.GetAddress(value);
            for (size_t c = 0; c < components; ++c, src += in_size, dst += out_size) {
                if (source_type == acc.componentType) {
                    std::memcpy(dst, src, in_size);
                    continue;
                }
                double v = decode_component(src, source_type, source.normalized());
                if (!encode_component(v, acc.componentType, acc.normalized, dst)) {
                    ctx_.fail(path, "decoded value " + std::to_string(v) + " of vertex " + std::to_string(p) +
                                        " does not fit componentType " + component_name(acc.componentType));
                }
            }
        }
    }

    void write_indices(const draco::Mesh& mesh, const tinygltf::Accessor& acc, uint8_t* dst,
                       const std::string& path) {
        size_t size = size_t(component_size(acc.componentType));
        for (draco::FaceIndex f(0); f < mesh.num_faces(); ++f) {
            for (draco::PointIndex point : mesh.face(f)) {
                if (!encode_component(double(point.value()), acc.componentType, false, dst)) {
                    ctx_.fail(path, "decoded index " + std::to_string(point.value()) +
                                        " does not fit componentType " + component_name(acc.componentType));
                }
                dst += size;
            }
        }
    }

    const Context& ctx_;
    tinygltf::Model& model_;
    uint64_t max_bytes_;
    int buffer_index_;
    uint64_t used_bytes_ = 0;
    std::vector<uint8_t> data_;
    bool views_added_ = false;
};

} // namespace

std::vector<DetachedIndices> detach_draco_indices(nlohmann::json& doc) {
    std::vector<DetachedIndices> detached;
    auto meshes = doc.find("meshes");
    if (meshes == doc.end()) {
        return detached;
    }
    for (size_t m = 0; m < meshes->size(); ++m) {
        nlohmann::json& primitives = (*meshes)[m]["primitives"];
        for (size_t p = 0; p < primitives.size(); ++p) {
            nlohmann::json& prim = primitives[p];
            auto ext = prim.find("extensions");
            if (ext != prim.end() && ext->contains(DRACO_EXTENSION) && prim.contains("indices")) {
                detached.push_back({m, p, prim["indices"].get<int>()});
                prim.erase("indices");
            }
        }
    }
    return detached;
}

void restore_draco_indices(tinygltf::Model& model, const std::vector<DetachedIndices>& detached) {
    for (const DetachedIndices& d : detached) {
        model.meshes[d.mesh].primitives[d.primitive].indices = d.accessor;
    }
}

void decode_draco_primitives(const Context& ctx, tinygltf::Model& model, uint64_t max_bytes) {
    DracoStage stage(ctx, model, max_bytes);
    for (size_t m = 0; m < model.meshes.size(); ++m) {
        for (size_t p = 0; p < model.meshes[m].primitives.size(); ++p) {
            tinygltf::Primitive& prim = model.meshes[m].primitives[p];
            if (prim.extensions.count(DRACO_EXTENSION) != 0) {
                stage.decode(prim, item("meshes", m) + "." + item("primitives", p));
            }
        }
    }
    stage.finish();
}

} // namespace scene::gltf
