// Reading glTF accessors out of tinygltf's buffers, after checking every byte they touch.
#pragma once
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "scene/import/gltf/context.h"

namespace scene::gltf {

// Checks every accessor (and its sparse parts) lies inside its bufferView and buffer, starts at a
// multiple of its component size, that element size fits byteStride, that normalized and min/max
// fit the type, and that sparse indices strictly increase below count. Throws InputError.
void validate_accessors(const Context& ctx, const tinygltf::Model& model, uint64_t max_bytes);

// One allowed storage for a use: componentType and whether it must be normalized.
struct ComponentRule {
    int component_type;
    bool normalized;
};

// Throws unless accessor's type is one of `types` and its component storage one of `rules`.
void expect_format(const Context& ctx, const tinygltf::Model& model, int accessor, const std::string& path,
                   std::initializer_list<int> types, std::initializer_list<ComponentRule> rules);

// The accessor as count * components floats, normalized integers mapped per the glTF spec,
// sparse substitution applied. Non-finite values are rejected.
std::vector<float> read_floats(const Context& ctx, const tinygltf::Model& model, int accessor,
                               const std::string& path);

// glTF requires min and max on some accessors (POSITION) and that they be the data's bounds.
// The loader computes bounds itself, so a missing or wrong one is only a warning.
void check_bounds(Context& ctx, const tinygltf::Model& model, int accessor, const std::string& path);

// A SCALAR unsigned-integer accessor (indices).
std::vector<uint32_t> read_uints(const tinygltf::Model& model, int accessor);

// Number of components of a tinygltf TINYGLTF_TYPE_* value.
int component_count(int type);

// Bytes of one component of a glTF componentType, and its name as the spec writes it.
uint64_t component_size(int component_type);
const char* component_name(int component_type);

// One component at p as the glTF spec's normalized mapping, or as its plain value.
double decode_component(const uint8_t* p, int component_type, bool normalized);

} // namespace scene::gltf
