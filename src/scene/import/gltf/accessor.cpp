#include "scene/import/gltf/accessor.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <sstream>

namespace scene::gltf {

namespace {

// a * b + c, or max() when the exact value does not fit 64 bits (then it fails every range check).
uint64_t mul_add(uint64_t a, uint64_t b, uint64_t c) {
    uint64_t product = 0;
    uint64_t sum = 0;
    if (__builtin_mul_overflow(a, b, &product) || __builtin_add_overflow(product, c, &sum)) {
        return std::numeric_limits<uint64_t>::max();
    }
    return sum;
}

template <class T> T load(const uint8_t* p) {
    T value; // host is little-endian like glTF (x86-64 and AArch64 Linux)
    std::memcpy(&value, p, sizeof(T));
    return value;
}

uint32_t decode_uint(const uint8_t* p, int component_type) {
    switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return load<uint8_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return load<uint16_t>(p);
    default:
        return load<uint32_t>(p);
    }
}

// Calls store(element_index, element_bytes) for each sparse substitution, in file order.
template <class Store> void visit_sparse(const tinygltf::Model& model, const tinygltf::Accessor& acc, Store store) {
    if (!acc.sparse.isSparse) {
        return;
    }
    uint64_t element = component_size(acc.componentType) * uint64_t(component_count(acc.type));
    const auto& sparse = acc.sparse;
    const tinygltf::BufferView& index_view = model.bufferViews[size_t(sparse.indices.bufferView)];
    const tinygltf::BufferView& value_view = model.bufferViews[size_t(sparse.values.bufferView)];
    const uint8_t* indices = model.buffers[size_t(index_view.buffer)].data.data() + index_view.byteOffset +
                             size_t(sparse.indices.byteOffset);
    const uint8_t* values = model.buffers[size_t(value_view.buffer)].data.data() + value_view.byteOffset +
                            size_t(sparse.values.byteOffset);
    uint64_t index_size = component_size(sparse.indices.componentType);
    for (size_t k = 0; k < size_t(sparse.count); ++k) {
        store(decode_uint(indices + k * index_size, sparse.indices.componentType), values + k * element);
    }
}

// Calls store(element_index, element_bytes) for the dense data, then for each sparse value.
// Only after validate_accessors: every pointer formed here is inside its buffer.
template <class Store>
void visit_elements(const tinygltf::Model& model, const tinygltf::Accessor& acc, Store store) {
    uint64_t element = component_size(acc.componentType) * uint64_t(component_count(acc.type));
    if (acc.bufferView >= 0) {
        const tinygltf::BufferView& view = model.bufferViews[size_t(acc.bufferView)];
        const uint8_t* base =
            model.buffers[size_t(view.buffer)].data.data() + view.byteOffset + acc.byteOffset;
        uint64_t stride = view.byteStride != 0 ? view.byteStride : element;
        for (size_t i = 0; i < acc.count; ++i) {
            store(i, base + i * stride);
        }
    }
    visit_sparse(model, acc, store);
}

// glTF: data of every accessor starts at a multiple of its component size, counted from the
// start of the buffer (bufferView.byteOffset + accessor.byteOffset).
void check_alignment(const Context& ctx, const tinygltf::Model& model, int view_index, uint64_t offset,
                     uint64_t size, const std::string& path) {
    uint64_t total = model.bufferViews[size_t(view_index)].byteOffset + offset;
    if (offset % size != 0 || total % size != 0) {
        ctx.fail(path, "byteOffset " + std::to_string(offset) + " (" + std::to_string(total) +
                           " in the buffer) is not a multiple of the component size " + std::to_string(size));
    }
}

void validate_view_range(const Context& ctx, const tinygltf::Model& model, int view_index, uint64_t offset,
                         uint64_t needed, const std::string& path) {
    const tinygltf::BufferView& view = model.bufferViews[size_t(view_index)];
    const tinygltf::Buffer& buffer = model.buffers[size_t(view.buffer)];
    if (uint64_t(view.byteOffset) + view.byteLength > buffer.data.size()) {
        ctx.fail(item("bufferViews", size_t(view_index)), "runs past the end of buffer " +
                                                              std::to_string(view.buffer) + " (" +
                                                              std::to_string(buffer.data.size()) + " bytes)");
    }
    uint64_t end = 0;
    if (__builtin_add_overflow(needed, offset, &end) || end > view.byteLength) {
        std::string amount =
            needed == std::numeric_limits<uint64_t>::max() ? "more than 2^64" : std::to_string(needed);
        ctx.fail(path, "needs " + amount + " bytes from byteOffset " + std::to_string(offset) +
                           " of bufferView " + std::to_string(view_index) + ", which has " +
                           std::to_string(view.byteLength));
    }
}

void validate_sparse(const Context& ctx, const tinygltf::Model& model, const tinygltf::Accessor& acc,
                     uint64_t element, const std::string& path) {
    const auto& sparse = acc.sparse;
    if (sparse.count <= 0 || uint64_t(sparse.count) > acc.count) {
        ctx.fail(path + ".sparse.count", std::to_string(sparse.count) + " is not in 1..count");
    }
    uint64_t index_size = component_size(sparse.indices.componentType);
    validate_view_range(ctx, model, sparse.indices.bufferView, uint64_t(sparse.indices.byteOffset),
                        mul_add(uint64_t(sparse.count), index_size, 0), path + ".sparse.indices");
    validate_view_range(ctx, model, sparse.values.bufferView, uint64_t(sparse.values.byteOffset),
                        mul_add(uint64_t(sparse.count), element, 0), path + ".sparse.values");
    // The spec: the sparse parts' bufferViews are plain arrays (no byteStride, no target).
    for (auto [view, part] : {std::pair{sparse.indices.bufferView, ".sparse.indices"},
                              std::pair{sparse.values.bufferView, ".sparse.values"}}) {
        const tinygltf::BufferView& v = model.bufferViews[size_t(view)];
        if (v.byteStride != 0 || v.target != 0) {
            ctx.fail(path + part + ".bufferView", "bufferView " + std::to_string(view) +
                                                      " has a byteStride or target, which sparse data must not have");
        }
    }
    check_alignment(ctx, model, sparse.indices.bufferView, uint64_t(sparse.indices.byteOffset), index_size,
                    path + ".sparse.indices");
    check_alignment(ctx, model, sparse.values.bufferView, uint64_t(sparse.values.byteOffset),
                    component_size(acc.componentType), path + ".sparse.values");
    std::optional<size_t> previous;
    visit_sparse(model, acc, [&](size_t index, const uint8_t*) {
        if (index >= acc.count) {
            ctx.fail(path + ".sparse.indices",
                     "index " + std::to_string(index) + " >= accessor count " + std::to_string(acc.count));
        }
        if (previous && index <= *previous) {
            ctx.fail(path + ".sparse.indices", "index " + std::to_string(index) + " follows " +
                                                   std::to_string(*previous) + " (they must strictly increase)");
        }
        previous = index;
    });
}

} // namespace

uint64_t component_size(int component_type) {
    switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return 2;
    default: // UNSIGNED_INT and FLOAT; the JSON pre-pass admitted no other value
        return 4;
    }
}

const char* component_name(int component_type) {
    switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
        return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT:
        return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        return "UNSIGNED_INT";
    default:
        return "FLOAT";
    }
}

double decode_component(const uint8_t* p, int component_type, bool normalized) {
    switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
        return normalized ? std::max(load<int8_t>(p) / 127.0, -1.0) : load<int8_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return normalized ? load<uint8_t>(p) / 255.0 : load<uint8_t>(p);
    case TINYGLTF_COMPONENT_TYPE_SHORT:
        return normalized ? std::max(load<int16_t>(p) / 32767.0, -1.0) : load<int16_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return normalized ? load<uint16_t>(p) / 65535.0 : load<uint16_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        return normalized ? load<uint32_t>(p) / 4294967295.0 : load<uint32_t>(p);
    default:
        return load<float>(p);
    }
}

int component_count(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR:
        return 1;
    case TINYGLTF_TYPE_VEC2:
        return 2;
    case TINYGLTF_TYPE_VEC3:
        return 3;
    case TINYGLTF_TYPE_VEC4:
    case TINYGLTF_TYPE_MAT2:
        return 4;
    case TINYGLTF_TYPE_MAT3:
        return 9;
    default:
        return 16;
    }
}

void validate_accessors(const Context& ctx, const tinygltf::Model& model, uint64_t max_bytes) {
    for (size_t i = 0; i < model.accessors.size(); ++i) {
        const tinygltf::Accessor& acc = model.accessors[i];
        std::string path = item("accessors", i);
        uint64_t element = component_size(acc.componentType) * uint64_t(component_count(acc.type));
        if (acc.normalized && component_size(acc.componentType) == 4) {
            ctx.fail(path + ".normalized", std::string(component_name(acc.componentType)) +
                                               " accessors cannot be normalized (only 8- and 16-bit integers)");
        }
        for (auto [bound, key] : {std::pair{&acc.minValues, ".min"}, std::pair{&acc.maxValues, ".max"}}) {
            if (!bound->empty() && bound->size() != size_t(component_count(acc.type))) {
                ctx.fail(path + key, std::to_string(bound->size()) + " values for " +
                                         std::to_string(component_count(acc.type)) + " components");
            }
        }
        if (acc.bufferView < 0) {
            // No bufferView means all zeros: the loader would allocate count * element bytes.
            if (mul_add(acc.count, element, 0) > max_bytes) {
                ctx.fail(path + ".count", std::to_string(acc.count) + " elements exceed the byte limit");
            }
        } else {
            const tinygltf::BufferView& view = model.bufferViews[size_t(acc.bufferView)];
            if (view.byteStride != 0 && view.byteStride < element) {
                ctx.fail(path, "element size " + std::to_string(element) + " is larger than bufferView " +
                                   std::to_string(acc.bufferView) + "'s byteStride " +
                                   std::to_string(view.byteStride));
            }
            check_alignment(ctx, model, acc.bufferView, acc.byteOffset, component_size(acc.componentType),
                            path + ".byteOffset");
            uint64_t stride = view.byteStride != 0 ? view.byteStride : element;
            validate_view_range(ctx, model, acc.bufferView, acc.byteOffset,
                                mul_add(acc.count - 1, stride, element), path);
        }
        if (acc.sparse.isSparse) {
            validate_sparse(ctx, model, acc, element, path);
        }
    }
}

void expect_format(const Context& ctx, const tinygltf::Model& model, int accessor, const std::string& path,
                   std::initializer_list<int> types, std::initializer_list<ComponentRule> rules) {
    const tinygltf::Accessor& acc = model.accessors[size_t(accessor)];
    if (std::find(types.begin(), types.end(), acc.type) == types.end()) {
        ctx.fail(path, "accessor " + std::to_string(accessor) + " has " +
                           std::to_string(component_count(acc.type)) +
                           " components per element, which this attribute does not allow");
    }
    for (const ComponentRule& rule : rules) {
        if (rule.component_type == acc.componentType && rule.normalized == acc.normalized) {
            return;
        }
    }
    ctx.fail(path, std::string("accessor ") + std::to_string(accessor) + " componentType " +
                       component_name(acc.componentType) + (acc.normalized ? " normalized" : "") +
                       " is not allowed here");
}

std::vector<float> read_floats(const Context& ctx, const tinygltf::Model& model, int accessor,
                               const std::string& path) {
    const tinygltf::Accessor& acc = model.accessors[size_t(accessor)];
    size_t n = size_t(component_count(acc.type));
    uint64_t size = component_size(acc.componentType);
    std::vector<float> out(acc.count * n, 0.0f);
    visit_elements(model, acc, [&](size_t i, const uint8_t* src) {
        for (size_t c = 0; c < n; ++c) {
            out[i * n + c] = float(decode_component(src + c * size, acc.componentType, acc.normalized));
        }
    });
    for (size_t i = 0; i < out.size(); ++i) {
        if (!std::isfinite(out[i])) {
            ctx.fail(path, "element " + std::to_string(i / n) + " is not finite (NaN or infinity)");
        }
    }
    return out;
}

void check_bounds(Context& ctx, const tinygltf::Model& model, int accessor, const std::string& path) {
    const tinygltf::Accessor& acc = model.accessors[size_t(accessor)];
    size_t n = size_t(component_count(acc.type));
    if (acc.minValues.empty() || acc.maxValues.empty()) {
        ctx.warn(path, "accessor " + std::to_string(accessor) + " has no min and max, which the spec requires " +
                           "here; bounds come from the data");
        return;
    }
    if (acc.bufferView < 0) {
        return; // the data is not in the accessor (KHR_draco_mesh_compression) or all zeros
    }
    uint64_t size = component_size(acc.componentType);
    // min and max hold the stored values, before normalization (glTF 2.0, accessor.min).
    std::vector<double> lo(n, std::numeric_limits<double>::infinity());
    std::vector<double> hi(n, -std::numeric_limits<double>::infinity());
    visit_elements(model, acc, [&](size_t, const uint8_t* src) {
        for (size_t c = 0; c < n; ++c) {
            double v = decode_component(src + c * size, acc.componentType, false);
            lo[c] = std::min(lo[c], v);
            hi[c] = std::max(hi[c], v);
        }
    });
    for (size_t c = 0; c < n; ++c) {
        // Compared as float32, the precision of the data, with room for a rounded last digit.
        auto differs = [](double declared, double actual) {
            return std::abs(float(declared) - float(actual)) > 1e-6 * std::max(1.0, std::abs(actual));
        };
        if (differs(acc.minValues[c], lo[c]) || differs(acc.maxValues[c], hi[c])) {
            std::ostringstream msg;
            msg << "accessor " << accessor << "'s min/max " << acc.minValues[c] << ".." << acc.maxValues[c]
                << " of component " << c << " differ from the data's " << lo[c] << ".." << hi[c]
                << "; bounds come from the data";
            ctx.warn(path, msg.str());
            return;
        }
    }
}

std::vector<uint32_t> read_uints(const tinygltf::Model& model, int accessor) {
    const tinygltf::Accessor& acc = model.accessors[size_t(accessor)];
    std::vector<uint32_t> out(acc.count, 0);
    visit_elements(model, acc,
                   [&](size_t i, const uint8_t* src) { out[i] = decode_uint(src, acc.componentType); });
    return out;
}

} // namespace scene::gltf
