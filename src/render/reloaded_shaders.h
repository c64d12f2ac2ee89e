// SPIR-V the viewer's hot reload compiled from the shader directory, for every pipeline that the
// renderer and its shadow maps build from the shaders embedded at build time.
#pragma once
#include <cstdint>
#include <vector>

namespace render {

struct ReloadedShaders {
    std::vector<uint32_t> vertex;          // phong.vert: the lit pass and the depth passes
    std::vector<uint32_t> fragment;        // phong.frag
    std::vector<uint32_t> shadow_depth;    // shadow_depth.frag
    std::vector<uint32_t> shadow_distance; // shadow_distance.frag
};

} // namespace render
