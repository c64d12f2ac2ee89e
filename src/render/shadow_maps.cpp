#include "render/shadow_maps.h"

#include <algorithm>
#include <cstring>
#include <span>
#include <utility>

#include "render/lit_pipelines.h"
#include "scene/config/shadow_config.h"
#include "vk/check.h"
#include "vk/descriptors.h"

// SPIR-V compiled at build time from shaders_glsl/ (glslangValidator --vn).
#include "phong.vert.h"
#include "shadow_depth.frag.h"
#include "shadow_distance.frag.h"

namespace render {
namespace {

constexpr VkShaderStageFlags BOTH_STAGES = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

// Hardware comparison with bilinear filtering: each lookup is already a 2x2 PCF (allowed on any
// format that supports depth comparison; filtering without comparison would need the format's
// linear-filter feature, which lavapipe's depth formats lack). Outside the map the border's depth
// 1 compares as lit. Cube maps ignore the address modes (their edges filter across faces).
vk::OwnedSampler create_compare_sampler(VkDevice device) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = VK_FILTER_LINEAR;
    info.minFilter = VK_FILTER_LINEAR;
    info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    info.addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
    info.addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
    info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    info.borderColor = VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE;
    info.compareEnable = VK_TRUE;
    info.compareOp = VK_COMPARE_OP_LESS_OR_EQUAL; // lit where the fragment is no farther than the map
    info.maxLod = 0.0f;
    VkSampler sampler = VK_NULL_HANDLE;
    VK_CHECK(vkCreateSampler(device, &info, nullptr, &sampler));
    return {device, sampler};
}

// Whether `prepared` can cover any texel of cube face `face` of the point light at `light`, from
// its primitive's bounds placed by its model matrix. Skinned and morphed draws move their
// vertices away from those bounds and are always drawn.
bool draw_reaches_face(const PreparedDraw& prepared, const scene::Primitive& primitive, const glm::vec3& light,
                       uint32_t face) {
    if (prepared.skin_influences != 0 || prepared.morphed >= 0)
        return true;
    const glm::mat4& world = prepared.push.model;
    const float scale = std::max({glm::length(glm::vec3(world[0])), glm::length(glm::vec3(world[1])),
                                  glm::length(glm::vec3(world[2]))});
    const glm::vec3 center(world * glm::vec4(primitive.bounds.center(), 1.0f));
    return scene::sphere_reaches_cube_face(center - light, primitive.bounds.radius() * scale, face);
}

} // namespace

ShadowSetLayouts create_shadow_set_layouts(VkDevice device) {
    ShadowSetLayouts layouts;
    layouts.lit = vk::create_set_layout(
        device, {
                    {gpu::BINDING_SHADOW, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, BOTH_STAGES},
                    {gpu::BINDING_SHADOW_MAPS, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                    {gpu::BINDING_POINT_SHADOW_MAPS, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                     VK_SHADER_STAGE_FRAGMENT_BIT},
                });
    layouts.depth =
        vk::create_set_layout(device, {{gpu::BINDING_SHADOW, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, BOTH_STAGES}});
    return layouts;
}

ShadowMaps::ShadowMaps(const vk::Context& context, vk::PipelineCache& cache, const ShadowSetLayouts& layouts,
                       VkPipelineLayout depth_layout)
    : context_(context), cache_(cache), depth_layout_(depth_layout),
      pool_(vk::create_descriptor_pool(context.device(), 2 * gpu::FRAMES_IN_FLIGHT,
                                       {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 2 * gpu::FRAMES_IN_FLIGHT},
                                        {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2 * gpu::FRAMES_IN_FLIGHT}})),
      sampler_(create_compare_sampler(context.device())) {
    for (Slot& slot : slots_) {
        slot.block = vk::Buffer(context, sizeof(gpu::ShadowBlock), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
        slot.lit_set = vk::allocate_set(context.device(), pool_.get(), layouts.lit.get());
        slot.depth_set = vk::allocate_set(context.device(), pool_.get(), layouts.depth.get());
        vk::DescriptorWriter()
            .uniform_buffer(gpu::BINDING_SHADOW, slot.block.handle(), 0, sizeof(gpu::ShadowBlock))
            .write(context.device(), slot.depth_set);
    }
    // Until shadows are first needed, 1x1 maps keep set 2 complete for pipelines that cast none.
    maps_ = create_layers(1, gpu::SHADOW_VIEWS, false);
    cubes_ = create_layers(1, gpu::CUBE_FACES, true);
    write_lit_sets();
}

ShadowMaps::Layers ShadowMaps::create_layers(uint32_t size, uint32_t layers, bool cube) const {
    Layers out;
    vk::ImageDesc desc{{size, size},
                       context_.depth_formats.shadow_map,
                       VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                       VK_IMAGE_ASPECT_DEPTH_BIT,
                       1,
                       VK_SAMPLE_COUNT_1_BIT,
                       layers};
    desc.array = !cube; // the lit pass samples a sampler2DArrayShadow, one layer or two
    desc.cube = cube;
    out.image = vk::Image(context_, desc);
    for (uint32_t layer = 0; layer < layers; ++layer) {
        VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        info.image = out.image.handle();
        info.viewType = VK_IMAGE_VIEW_TYPE_2D;
        info.format = context_.depth_formats.shadow_map;
        info.subresourceRange = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, layer, 1};
        VkImageView view = VK_NULL_HANDLE;
        VK_CHECK(vkCreateImageView(context_.device(), &info, nullptr, &view));
        out.attachments.emplace_back(context_.device(), view);
    }
    return out;
}

void ShadowMaps::write_lit_sets() {
    for (Slot& slot : slots_) {
        vk::DescriptorWriter()
            .uniform_buffer(gpu::BINDING_SHADOW, slot.block.handle(), 0, sizeof(gpu::ShadowBlock))
            .sampled_image(gpu::BINDING_SHADOW_MAPS, maps_.image.view(), sampler_.get())
            .sampled_image(gpu::BINDING_POINT_SHADOW_MAPS, cubes_.image.view(), sampler_.get())
            .write(context_.device(), slot.lit_set);
    }
}

VkPipeline ShadowMaps::depth_pipeline(const GpuMaterial& material, bool distance, uint32_t skin_influences) {
    const bool mask = material.alpha_mode == scene::AlphaMode::Mask;
    const DepthKey key{mask, mask ? material.features : 0u, distance, skin_influences};
    auto it = pipelines_.find(key);
    if (it != pipelines_.end())
        return it->second.get();
    return pipelines_.emplace(key, create_pipeline(key)).first->second.get();
}

vk::OwnedPipeline ShadowMaps::create_pipeline(const DepthKey& key) const {
    const bool distance = key.distance, mask = key.mask;
    vk::GraphicsPipelineDesc desc;
    desc.vertex_spirv = shaders_.vertex.empty() ? std::span<const uint32_t>(spv_phong_vert) : shaders_.vertex;
    if (distance)
        desc.fragment_spirv = shaders_.shadow_distance.empty() ? std::span<const uint32_t>(spv_shadow_distance_frag)
                                                               : shaders_.shadow_distance;
    else
        desc.fragment_spirv = shaders_.shadow_depth.empty() ? std::span<const uint32_t>(spv_shadow_depth_frag)
                                                            : shaders_.shadow_depth;
    desc.constants = {{gpu::SPEC_SHADOW_PASS, 1u}, {gpu::SPEC_ALPHA_MASK, mask ? 1u : 0u},
                      {gpu::SPEC_MATERIAL, key.material}, {gpu::SPEC_POINT_LIGHTS, 0u},
                      {gpu::SPEC_SKIN_INFLUENCES, key.skin_influences}};
    desc.vertex_bindings = {{0, sizeof(scene::Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    desc.vertex_attributes = lit_vertex_attributes();
    desc.layout = depth_layout_;
    desc.depth_format = context_.depth_formats.shadow_map;
    desc.depth_bias = !distance; // a written depth takes no hardware bias: phong.frag biases the distance
    return vk::create_graphics_pipeline(context_, cache_.handle(), desc);
}

void ShadowMaps::reload(const ReloadedShaders& shaders, const std::function<void()>& wait_unused) {
    ReloadedShaders previous = std::exchange(shaders_, shaders);
    std::map<DepthKey, vk::OwnedPipeline> rebuilt;
    try {
        for (const auto& [key, old] : pipelines_)
            rebuilt.emplace(key, create_pipeline(key));
    } catch (...) {
        shaders_ = std::move(previous); // back to the shaders that worked
        throw;
    }
    wait_unused();
    pipelines_ = std::move(rebuilt);
}

bool ShadowMaps::Rendered::operator==(const Rendered& other) const {
    // A map that draws nothing is the same whatever its view.
    return casts == other.casts &&
           (!casts || (slope_bias == other.slope_bias && std::memcmp(&view, &other.view, sizeof(view)) == 0));
}

void ShadowMaps::record(VkCommandBuffer cmd, uint32_t slot, VkDescriptorSet frame_set,
                        const scene::FrameState& state, const scene::Model& model, const GpuModel& gpu_model,
                        const DrawList& draws, const std::function<void()>& wait_idle) {
    std::memcpy(slots_[slot].block.mapped(), &state.shadow, sizeof(state.shadow));
    if (state.features.shadows != 0) {
        const uint32_t size = state.shadow_config->map_size;
        // The spot's layer (after the directional light's) only while the spot casts: one that
        // follows the camera has no map, and its layer would be 16 MiB unused at 2048².
        const uint32_t layers = (state.features.shadows & gpu::LIGHT_SPOT) != 0 ? gpu::SHADOW_VIEW_SPOT + 1 : 1;
        if (maps_.image.desc().extent.width != size || maps_.image.desc().layers != layers) {
            wait_idle(); // frames in flight still sample the old maps through set 2
            maps_ = create_layers(size, layers, false);
            rendered_ = {};
            write_lit_sets();
        }
        const uint32_t casting[gpu::SHADOW_VIEWS] = {gpu::LIGHT_DIRECTIONAL, gpu::LIGHT_SPOT};
        const float slope_bias = scene::shadow_slope_bias(*state.shadow_config);
        for (uint32_t view = 0; view < layers; ++view) {
            const Rendered inputs{state.shadow.views[view], (state.features.shadows & casting[view]) != 0, slope_bias};
            if (!rendered_[view] || !(*rendered_[view] == inputs)) {
                render(cmd, slot, frame_set, {&maps_, view, 1, view, inputs.casts, false, slope_bias}, model,
                       gpu_model, draws);
                rendered_[view] = inputs;
            }
        }
        maps_.readable = true; // every layer has been rendered or cleared
    }
    if ((state.features.shadows & gpu::LIGHT_POINT) != 0)
        record_cubes(cmd, slot, frame_set, state, model, gpu_model, draws, wait_idle);
    for (Layers* layers : {&maps_, &cubes_}) {
        if (layers->readable)
            continue;
        // Never rendered (no light casts yet): the lit pipelines' set 2 still needs readable maps.
        vk::transition(cmd, layers->image.handle(), VK_IMAGE_ASPECT_DEPTH_BIT,
                       {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                        VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                        VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
        layers->readable = true;
    }
}

void ShadowMaps::record_cubes(VkCommandBuffer cmd, uint32_t slot, VkDescriptorSet frame_set,
                              const scene::FrameState& state, const scene::Model& model, const GpuModel& gpu_model,
                              const DrawList& draws, const std::function<void()>& wait_idle) {
    const uint32_t lights = state.features.point_lights;
    const uint32_t face = scene::point_face_size(*state.shadow_config, lights);
    if (cubes_.image.desc().extent.width != face || cubes_.image.desc().layers != lights * gpu::CUBE_FACES) {
        wait_idle();
        cubes_ = create_layers(face, lights * gpu::CUBE_FACES, true);
        rendered_points_ = {};
        write_lit_sets();
    }
    for (uint32_t light = 0; light < lights; ++light) {
        const glm::vec4& inputs = state.shadow.points[light];
        if (rendered_points_[light] == inputs)
            continue;
        const uint32_t first = light * gpu::CUBE_FACES;
        render(cmd, slot, frame_set,
               {&cubes_, first, gpu::CUBE_FACES, gpu::SHADOW_VIEWS + first, true, true, 0.0f, glm::vec3(inputs)},
               model, gpu_model, draws);
        rendered_points_[light] = inputs;
    }
    cubes_.readable = true;
}

void ShadowMaps::render(VkCommandBuffer cmd, uint32_t slot, VkDescriptorSet frame_set, const Pass& pass,
                        const scene::Model& model, const GpuModel& gpu_model, const DrawList& draws) {
    // The layers are cleared, so a light that casts nothing reads as lit. The source stage orders
    // the writes after the fragment shaders of earlier frames that sampled the map.
    const VkImage image = pass.target->image.handle();
    vk::transition(cmd, image, VK_IMAGE_ASPECT_DEPTH_BIT,
                   {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE,
                    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT},
                   0, 1, pass.first, pass.count);
    for (uint32_t i = 0; i < pass.count; ++i) {
        VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        depth.imageView = pass.target->attachments[pass.first + i].get();
        depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
        depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        depth.clearValue.depthStencil = {1.0f, 0};
        VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
        rendering.renderArea = {{0, 0}, pass.target->image.desc().extent};
        rendering.layerCount = 1;
        rendering.pDepthAttachment = &depth;
        vkCmdBeginRendering(cmd, &rendering);
        if (pass.casts)
            record_casters(cmd, slot, frame_set, pass, pass.first_instance + i, model, gpu_model, draws);
        vkCmdEndRendering(cmd);
    }
    if (pass.casts)
        ++render_count_;
    vk::transition(cmd, image, VK_IMAGE_ASPECT_DEPTH_BIT,
                   {VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                    VK_ACCESS_2_SHADER_SAMPLED_READ_BIT},
                   0, 1, pass.first, pass.count);
}

void ShadowMaps::record_casters(VkCommandBuffer cmd, uint32_t slot, VkDescriptorSet frame_set, const Pass& pass,
                                uint32_t instance, const scene::Model& model, const GpuModel& gpu_model,
                                const DrawList& draws) {
    const VkExtent2D extent = pass.target->image.desc().extent;
    VkViewport viewport{0, 0, float(extent.width), float(extent.height), 0, 1};
    VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    // The constant term is in units of the map format's own precision; the slope term in
    // texels of depth slope is what keeps lit surfaces from shadowing themselves.
    if (!pass.distance)
        vkCmdSetDepthBias(cmd, 1.0f, 0.0f, pass.slope_bias);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, depth_layout_, gpu::SET_FRAME, 1, &frame_set, 0,
                            nullptr);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, depth_layout_, gpu::SET_SHADOW, 1,
                            &slots_[slot].depth_set, 0, nullptr);
    DrawRecorder recorder(cmd, depth_layout_, model, gpu_model);
    // Blended surfaces are see-through and cast no shadow; opaque and masked ones do, a
    // double-sided one from both faces.
    for (const PreparedDraw& prepared : draws.opaque()) {
        // A cube face draws only what its frustum can see: the other faces' casters would cost
        // their vertices and triangle setup for nothing.
        if (pass.distance && !draw_reaches_face(prepared, model.primitives[prepared.primitive], pass.light,
                                                (instance - gpu::SHADOW_VIEWS) % gpu::CUBE_FACES))
            continue;
        const GpuMaterial& material = gpu_model.materials()[prepared.material];
        // A cube face's axes (phong.vert, cube_face_clip) are a mirror image of a camera's: its
        // front faces wind the other way, as a mirrored node's do. The instance index names the
        // shadow view or cube face phong.vert projects into.
        recorder.draw(prepared, depth_pipeline(material, pass.distance, prepared.skin_influences), pass.distance,
                      instance);
    }
}

} // namespace render
