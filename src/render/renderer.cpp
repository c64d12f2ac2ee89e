#include "render/renderer.h"

#include <cstring>

#include "vk/check.h"
#include "vk/descriptors.h"

namespace render {
namespace {

VkDeviceSize align_up(VkDeviceSize value, VkDeviceSize alignment) {
    return (value + alignment - 1) / alignment * alignment;
}

constexpr VkShaderStageFlags BOTH_STAGES = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

const VkDeviceSize BLOCK_SIZES[4] = {sizeof(gpu::CameraBlock), sizeof(gpu::DirectionalBlock),
                                     sizeof(gpu::PointLightsBlock), sizeof(gpu::SpotBlock)};

} // namespace

Renderer::Renderer(const vk::Context& context, vk::PipelineCache& cache, VkFormat color_format,
                   VkSampleCountFlagBits samples)
    : context_(context), samples_(samples),
      frame_layout_(vk::create_set_layout(context.device(),
                                          {
                                              {gpu::BINDING_CAMERA, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, BOTH_STAGES},
                                              {gpu::BINDING_DIRECTIONAL, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, BOTH_STAGES},
                                              {gpu::BINDING_POINTS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, BOTH_STAGES},
                                              {gpu::BINDING_SPOT, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, BOTH_STAGES},
                                              {gpu::BINDING_JOINTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT},
                                              {gpu::BINDING_SKIN_VERTICES, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT},
                                          })),
      material_layout_(vk::create_set_layout(
          context.device(), {
                              {gpu::BINDING_MATERIAL, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT},
                              {gpu::BINDING_DIFFUSE_MAP, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                              {gpu::BINDING_SPECULAR_MAP, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                              {gpu::BINDING_NORMAL_MAP, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                              {gpu::BINDING_EMISSIVE_MAP, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                              {gpu::BINDING_OCCLUSION_MAP, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                              {gpu::BINDING_METALLIC_ROUGHNESS_MAP, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                              {gpu::BINDING_SPECULAR_STRENGTH_MAP, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                          })),
      // One layout for both pipelines, so set 0 stays bound across them (layouts are compatible
      // only with identical push-constant ranges).
      shadow_layouts_(create_shadow_set_layouts(context.device())), environment_(context, cache),
      layout_(vk::create_pipeline_layout(context.device(),
                                         {frame_layout_.get(), material_layout_.get(), shadow_layouts_.lit.get(),
                                          environment_.layout()},
                                         {BOTH_STAGES, 0, sizeof(gpu::DrawPush)})),
      depth_layout_(vk::create_pipeline_layout(context.device(),
                                               {frame_layout_.get(), material_layout_.get(), shadow_layouts_.depth.get()},
                                               {BOTH_STAGES, 0, sizeof(gpu::DrawPush)})),
      pool_(vk::create_descriptor_pool(context.device(), gpu::FRAMES_IN_FLIGHT,
                                       {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 4 * gpu::FRAMES_IN_FLIGHT},
                                        {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2 * gpu::FRAMES_IN_FLIGHT}})),
      lit_pipelines_(context, cache, layout_.get(), color_format, context.depth_formats.attachment, samples),
      light_cubes_(context, cache, layout_.get(), color_format, context.depth_formats.attachment, samples),
      shadow_maps_(context, cache, shadow_layouts_, depth_layout_.get()), joints_(context, nullptr), frames_(context) {
    static_assert(sizeof(gpu::DrawPush) >= sizeof(gpu::CubePush));
    VkDeviceSize alignment = context.properties.limits.minUniformBufferOffsetAlignment;
    VkDeviceSize total = 0;
    for (int i = 0; i < 4; ++i) {
        block_offsets_[i] = total;
        total = align_up(total + BLOCK_SIZES[i], alignment);
    }
    vk::DescriptorWriter writer;
    for (FrameUniforms& frame : uniforms_) {
        frame.buffer = vk::Buffer(context, total, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                  VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
        frame.set = vk::allocate_set(context.device(), pool_.get(), frame_layout_.get());
        VkBuffer buffer = frame.buffer.handle();
        writer.uniform_buffer(gpu::BINDING_CAMERA, buffer, block_offsets_[0], BLOCK_SIZES[0])
            .uniform_buffer(gpu::BINDING_DIRECTIONAL, buffer, block_offsets_[1], BLOCK_SIZES[1])
            .uniform_buffer(gpu::BINDING_POINTS, buffer, block_offsets_[2], BLOCK_SIZES[2])
            .uniform_buffer(gpu::BINDING_SPOT, buffer, block_offsets_[3], BLOCK_SIZES[3]);
        joints_.point(writer, uint32_t(&frame - uniforms_.data()));
        writer.write(context.device(), frame.set);
    }
}

Renderer::~Renderer() {
    vkDeviceWaitIdle(context_.device()); // frames in flight still use the pipelines and uniforms
}

void Renderer::set_model(const scene::Model& model, const GpuModel& gpu_model,
                         const scene::FrameFeatures& expected) {
    model_ = &model;
    gpu_model_ = &gpu_model;
    draws_.emplace(model, gpu_model);
    morphs_.emplace(context_, model);
    shadow_maps_.invalidate();
    placed_pose_.clear();
    placed_weights_.clear();
    for (const PreparedDraw& prepared : draws_->opaque())
        lit_pipelines_.get(LitVariant(gpu_model.materials()[prepared.material], expected, prepared.skin_influences));
    for (const PreparedDraw& prepared : draws_->blended_back_to_front(glm::vec3(0.0f)))
        lit_pipelines_.get(LitVariant(gpu_model.materials()[prepared.material], expected, prepared.skin_influences));
    // Set 0's skin bindings are re-pointed at the new model's buffers: no frame may be in flight.
    wait_idle();
    joints_ = JointBuffer(context_, &model);
    vk::DescriptorWriter writer;
    for (uint32_t slot = 0; slot < gpu::FRAMES_IN_FLIGHT; ++slot) {
        joints_.point(writer, slot);
        writer.write(context_.device(), uniforms_[slot].set);
    }
    rest_joints_.clear();
    if (model.rig.joint_matrix_count > 0) {
        scene::Pose rest;
        scene::evaluate_pose(model.rig, {}, 0.0, rest);
        rest_joints_ = std::move(rest.joint_matrices);
    }
}

void Renderer::reload_shaders(const ReloadedShaders& shaders) {
    shadow_maps_.reload(shaders, [this] { wait_idle(); });
    lit_pipelines_.reload(shaders.vertex, shaders.fragment, [this] { wait_idle(); });
}

DrawStats Renderer::record(VkCommandBuffer cmd, uint32_t slot, const Target& target,
                           const scene::FrameState& state, bool light_cubes) {
    const FrameUniforms& frame = uniforms_[slot];
    auto* mapped = static_cast<uint8_t*>(frame.buffer.mapped());
    std::memcpy(mapped + block_offsets_[0], &state.camera, sizeof(state.camera));
    std::memcpy(mapped + block_offsets_[1], &state.directional, sizeof(state.directional));
    std::memcpy(mapped + block_offsets_[2], &state.points, sizeof(state.points));
    std::memcpy(mapped + block_offsets_[3], &state.spot, sizeof(state.spot));
    if (model_->rig.joint_matrix_count > 0)
        joints_.write(slot, state.pose ? state.pose->joint_matrices : rest_joints_);
    if (state.pose && (state.pose->node_world != placed_pose_ || state.pose->weights != placed_weights_)) {
        // Before the shadow passes, which draw the same placed draws. The casters moved (a new
        // pose: joints follow their nodes; or new morph weights), so the maps are drawn again.
        draws_->place(*state.pose, *model_);
        placed_pose_ = state.pose->node_world;
        placed_weights_ = state.pose->weights;
        shadow_maps_.invalidate();
    }
    if (!morphs_->empty()) {
        // Also before the shadow passes. Without a pose the rest weights hold (mesh or node weights).
        draws_->use_morphed_vertices(
            morphs_->update(slot, state.pose ? state.pose->weights : model_->rig.rest_weights));
    }
    shadow_maps_.record(cmd, slot, frame.set, state, *model_, *gpu_model_, *draws_, [this] { wait_idle(); });

    // From UNDEFINED: the clear replaces the contents. The source stages order this frame's
    // writes after the last frame's reads of the image (a present or a read-back copy).
    vk::transition(cmd, target.color_image, VK_IMAGE_ASPECT_COLOR_BIT,
                   {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                    VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});
    vk::transition(
        cmd, target.depth_image, VK_IMAGE_ASPECT_DEPTH_BIT,
        {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
         VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
         VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
         VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
         VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT});

    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = target.color_view;
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    if (samples_ != VK_SAMPLE_COUNT_1_BIT) {
        // The samples live only for the frame: resolved (averaged) into the target, then dropped.
        vk::transition(cmd, target.msaa_image, VK_IMAGE_ASPECT_COLOR_BIT,
                       {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                        VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                        VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});
        color.imageView = target.msaa_view;
        color.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
        color.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
        color.resolveImageView = target.color_view;
        color.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    }
    color.clearValue.color = {{state.background.r, state.background.g, state.background.b, 1.0f}};
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = target.depth_view;
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    depth.clearValue.depthStencil = {1.0f, 0};
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, target.extent};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &color;
    rendering.pDepthAttachment = &depth;
    vkCmdBeginRendering(cmd, &rendering);

    VkViewport viewport{0, 0, float(target.extent.width), float(target.extent.height), 0, 1};
    VkRect2D scissor{{0, 0}, target.extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), gpu::SET_FRAME, 1, &frame.set,
                            0, nullptr);
    const VkDescriptorSet shadow_set = shadow_maps_.lit_set(slot);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), gpu::SET_SHADOW, 1, &shadow_set,
                            0, nullptr);
    const VkDescriptorSet environment_set = environment_.set();
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), gpu::SET_ENVIRONMENT, 1,
                            &environment_set, 0, nullptr);

    DrawStats stats;
    record_model(cmd, state, stats);
    if (light_cubes)
        light_cubes_.record(cmd, state.points, state.features.point_lights, state.light_cube_size, stats);
    vkCmdEndRendering(cmd);
    return stats;
}

void Renderer::record_model(VkCommandBuffer cmd, const scene::FrameState& state, DrawStats& stats) {
    DrawRecorder recorder(cmd, layout_.get(), *model_, *gpu_model_);
    auto draw = [&](const PreparedDraw& prepared) {
        const GpuMaterial& material = gpu_model_->materials()[prepared.material];
        recorder.draw(prepared, lit_pipelines_.get(LitVariant(material, state.features, prepared.skin_influences)));
    };
    for (const PreparedDraw& prepared : draws_->opaque())
        draw(prepared);
    for (const PreparedDraw& prepared : draws_->blended_back_to_front(glm::vec3(state.camera.position)))
        draw(prepared);
    stats.draw_calls += recorder.stats().draw_calls;
    stats.triangles += recorder.stats().triangles;
}

} // namespace render
