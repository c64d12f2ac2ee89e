#include "render/lit_pipelines.h"

// SPIR-V compiled at build time from shaders_glsl/ (glslangValidator --vn).
#include "phong.frag.h"
#include "phong.vert.h"

namespace render {
namespace {

static_assert(gpu::DEBUG_VIEW_COUNT == scene::DEBUG_VIEW_COUNT, "a debug view without a shader code");

uint32_t debug_view_code(scene::DebugView view) {
    switch (view) {
    case scene::DebugView::None:
        return gpu::DEBUG_NONE;
    case scene::DebugView::Normals:
        return gpu::DEBUG_NORMALS;
    case scene::DebugView::Tangents:
        return gpu::DEBUG_TANGENTS;
    case scene::DebugView::Uv:
        return gpu::DEBUG_UV;
    case scene::DebugView::Diffuse:
        return gpu::DEBUG_DIFFUSE;
    case scene::DebugView::Specular:
        return gpu::DEBUG_SPECULAR;
    case scene::DebugView::Lighting:
        return gpu::DEBUG_LIGHTING;
    case scene::DebugView::Shadow:
        return gpu::DEBUG_SHADOW;
    }
    return gpu::DEBUG_NONE;
}

uint32_t shading_code(scene::Shading shading) {
    switch (shading) {
    case scene::Shading::Blinn:
        return gpu::SHADING_BLINN;
    case scene::Shading::Pbr:
        return gpu::SHADING_PBR;
    default:
        return gpu::SHADING_PHONG;
    }
}

// The material bits only PBR shading reads: left out of Phong and Blinn variants, which would
// otherwise be compiled twice for the same code.
constexpr uint32_t PBR_ONLY_MATERIAL_BITS = gpu::MATERIAL_SPECULAR_COLOR | gpu::MATERIAL_OCCLUSION_MAP |
                                            (((1u << gpu::SLOT_OCCLUSION) | (1u << gpu::SLOT_METALLIC_ROUGHNESS) |
                                              (1u << gpu::SLOT_SPECULAR_STRENGTH))
                                             << gpu::MATERIAL_UV1_SHIFT);

} // namespace

std::vector<VkVertexInputAttributeDescription> lit_vertex_attributes() {
    return {
        {gpu::ATTR_POSITION, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, position)},
        {gpu::ATTR_NORMAL, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, normal)},
        {gpu::ATTR_UV0, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(scene::Vertex, uv0)},
        {gpu::ATTR_UV1, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(scene::Vertex, uv1)},
        {gpu::ATTR_TANGENT, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(scene::Vertex, tangent)},
        {gpu::ATTR_COLOR, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(scene::Vertex, color)},
    };
}

LitVariant::LitVariant(const GpuMaterial& gpu_material, const scene::FrameFeatures& frame, uint32_t skin)
    : alpha_mode(gpu_material.alpha_mode),
      material(frame.shading == scene::Shading::Pbr ? gpu_material.features
                                                     : gpu_material.features & ~PBR_ONLY_MATERIAL_BITS),
      point_lights(frame.point_lights),
      light_kinds((frame.directional ? gpu::LIGHT_DIRECTIONAL : 0u) | (frame.spot ? gpu::LIGHT_SPOT : 0u)),
      shading(shading_code(frame.shading)),
      debug_view(debug_view_code(frame.debug)), shadows(frame.shadows), skin_influences(skin),
      environment(frame.environment && frame.shading == scene::Shading::Pbr) {}

LitPipelines::LitPipelines(const vk::Context& context, vk::PipelineCache& cache, VkPipelineLayout layout,
                           VkFormat color_format, VkFormat depth_format, VkSampleCountFlagBits samples)
    : context_(context), cache_(cache), layout_(layout), color_format_(color_format),
      depth_format_(depth_format), samples_(samples) {}

VkPipeline LitPipelines::get(const LitVariant& variant) {
    auto it = pipelines_.find(variant);
    if (it == pipelines_.end())
        it = pipelines_.emplace(variant, create(variant)).first;
    return it->second.get();
}

vk::OwnedPipeline LitPipelines::create(const LitVariant& variant) const {
    vk::GraphicsPipelineDesc desc;
    desc.vertex_spirv = spv_phong_vert;
    desc.fragment_spirv = spv_phong_frag;
    if (!vertex_spirv_.empty()) {
        desc.vertex_spirv = vertex_spirv_;
        desc.fragment_spirv = fragment_spirv_;
    }
    const scene::AlphaMode alpha_mode = variant.alpha_mode;
    desc.constants = {{gpu::SPEC_ALPHA_MASK, alpha_mode == scene::AlphaMode::Mask ? 1u : 0u},
                      {gpu::SPEC_POINT_LIGHTS, variant.point_lights},
                      {gpu::SPEC_DEBUG_VIEW, variant.debug_view},
                      {gpu::SPEC_SHADING, variant.shading},
                      {gpu::SPEC_LIGHT_KINDS, variant.light_kinds},
                      {gpu::SPEC_MATERIAL, variant.material},
                      {gpu::SPEC_SHADOWS, variant.shadows},
                      {gpu::SPEC_SKIN_INFLUENCES, variant.skin_influences},
                      {gpu::SPEC_ENVIRONMENT, variant.environment ? 1u : 0u}};
    desc.vertex_bindings = {{0, sizeof(scene::Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    desc.vertex_attributes = lit_vertex_attributes();
    desc.layout = layout_;
    desc.color_format = color_format_;
    desc.depth_format = depth_format_;
    desc.samples = samples_;
    desc.alpha_blend = alpha_mode == scene::AlphaMode::Blend;
    desc.depth_write = alpha_mode != scene::AlphaMode::Blend; // blended surfaces must not hide what lies behind
    return vk::create_graphics_pipeline(context_, cache_.handle(), desc);
}

void LitPipelines::reload(std::vector<uint32_t> vertex_spirv, std::vector<uint32_t> fragment_spirv,
                          const std::function<void()>& wait_unused) {
    std::swap(vertex_spirv_, vertex_spirv);
    std::swap(fragment_spirv_, fragment_spirv);
    std::map<LitVariant, vk::OwnedPipeline> rebuilt;
    try {
        for (const auto& [variant, old] : pipelines_)
            rebuilt.emplace(variant, create(variant));
    } catch (...) {
        std::swap(vertex_spirv_, vertex_spirv); // back to the shaders that worked
        std::swap(fragment_spirv_, fragment_spirv);
        throw;
    }
    wait_unused();
    pipelines_ = std::move(rebuilt);
}

} // namespace render
