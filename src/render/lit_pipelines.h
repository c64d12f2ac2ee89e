// The lit (Phong) pipelines: one per variant of the shaders' specialization constants, created on
// first use and kept; the viewer's hot reload replaces their shaders.
#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <vector>

#include "interface.h"
#include "render/gpu_model.h"
#include "scene/eval/frame_state.h"
#include "vk/context.h"
#include "vk/owned.h"
#include "vk/pipeline.h"

namespace render {

// What a lit pipeline is specialised for (the SPEC_* constants of shaders_glsl/interface.h): the
// draw's material and the frame's features.
struct LitVariant {
    scene::AlphaMode alpha_mode = scene::AlphaMode::Opaque;
    uint32_t material = 0;     // gpu::MATERIAL_* bits
    uint32_t point_lights = 0; // SPEC_POINT_LIGHTS
    uint32_t light_kinds = 0;  // gpu::LIGHT_* bits
    uint32_t shading = gpu::SHADING_PHONG;
    uint32_t debug_view = gpu::DEBUG_NONE;
    uint32_t shadows = 0; // gpu::LIGHT_* bits: SPEC_SHADOWS
    uint32_t skin_influences = 0; // SPEC_SKIN_INFLUENCES: the draw's (PreparedDraw::skin_influences)
    bool environment = false;     // SPEC_ENVIRONMENT: PBR with an image-based light

    LitVariant(const GpuMaterial& material, const scene::FrameFeatures& frame, uint32_t skin_influences = 0);
    auto operator<=>(const LitVariant&) const = default;
};

// The vertex attributes phong.vert reads from scene::Vertex (the lit and the shadow depth pipelines).
std::vector<VkVertexInputAttributeDescription> lit_vertex_attributes();

class LitPipelines {
public:
    // `layout` is the renderer's pipeline layout; pipelines render to `color_format` + `depth_format`.
    LitPipelines(const vk::Context& context, vk::PipelineCache& cache, VkPipelineLayout layout,
                 VkFormat color_format, VkFormat depth_format, VkSampleCountFlagBits samples);

    // The variant's pipeline, created on first use. The alpha mode also sets the fixed-function
    // state: blending and no depth writes for Blend.
    VkPipeline get(const LitVariant& variant);

    // Rebuilds every existing variant from new SPIR-V. On failure nothing changes and VulkanError
    // propagates; on success `wait_unused` is called before the old pipelines are destroyed.
    void reload(std::vector<uint32_t> vertex_spirv, std::vector<uint32_t> fragment_spirv,
                const std::function<void()>& wait_unused);

private:
    vk::OwnedPipeline create(const LitVariant& variant) const;

    const vk::Context& context_;
    vk::PipelineCache& cache_;
    VkPipelineLayout layout_;
    VkFormat color_format_;
    VkFormat depth_format_;
    VkSampleCountFlagBits samples_;
    std::vector<uint32_t> vertex_spirv_; // empty: the shaders embedded at build time
    std::vector<uint32_t> fragment_spirv_;
    std::map<LitVariant, vk::OwnedPipeline> pipelines_;
};

} // namespace render
