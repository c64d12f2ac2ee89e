#include "render/renderer.h"

#include <algorithm>
#include <cstring>

#include "vk/check.h"
#include <glm/gtc/matrix_transform.hpp>

#include "vk/descriptors.h"

// SPIR-V compiled at build time from shaders_glsl/ (glslangValidator --vn).
#include "light_cube.frag.h"
#include "light_cube.vert.h"
#include "phong.frag.h"
#include "phong.vert.h"

namespace render {
namespace {

constexpr float LIGHT_CUBE_SIZE = 0.2f; // as the original's lamp cube

std::vector<VkVertexInputAttributeDescription> lit_attributes() {
    return {
        {gpu::ATTR_POSITION, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, position)},
        {gpu::ATTR_NORMAL, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, normal)},
        {gpu::ATTR_UV0, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(scene::Vertex, uv0)},
        {gpu::ATTR_UV1, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(scene::Vertex, uv1)},
        {gpu::ATTR_TANGENT, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(scene::Vertex, tangent)},
        {gpu::ATTR_COLOR, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(scene::Vertex, color)},
    };
}

VkDeviceSize align_up(VkDeviceSize value, VkDeviceSize alignment) {
    return (value + alignment - 1) / alignment * alignment;
}

gpu::DrawPush draw_push(const glm::mat4& world) {
    gpu::DrawPush push{};
    push.model = world;
    glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(world)));
    for (int i = 0; i < 3; ++i)
        push.normal_matrix[i] = glm::vec4(normal_matrix[i], 0.0f);
    push.normal_matrix[0].w = glm::determinant(glm::mat3(world)) < 0.0f ? -1.0f : 1.0f;
    return push;
}

VkPipelineLayout create_pipeline_layout(VkDevice device, std::initializer_list<VkDescriptorSetLayout> sets,
                                        uint32_t push_size) {
    std::vector<VkDescriptorSetLayout> layouts(sets);
    VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, push_size};
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    info.setLayoutCount = static_cast<uint32_t>(layouts.size());
    info.pSetLayouts = layouts.data();
    info.pushConstantRangeCount = 1;
    info.pPushConstantRanges = &range;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VK_CHECK(vkCreatePipelineLayout(device, &info, nullptr, &layout));
    return layout;
}

} // namespace

LitVariant::LitVariant(const GpuMaterial& gpu_material, const scene::FrameState& frame)
    : alpha_mode(gpu_material.alpha_mode), material(gpu_material.features),
      point_lights(frame.points.count.x),
      light_kinds((frame.directional.direction.w > 0.0f ? gpu::LIGHT_DIRECTIONAL : 0u) |
                  (frame.spot.position.w > 0.0f ? gpu::LIGHT_SPOT : 0u)),
      shading(frame.camera.options.x), debug_view(frame.camera.options.y) {}

Renderer::Renderer(const vk::Context& context, vk::PipelineCache& cache, VkFormat color_format)
    : context_(context), cache_(cache), color_format_(color_format) {
    VkDevice device = context.device;
    const VkShaderStageFlags both = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    frame_layout_ =
        vk::create_set_layout(device, {
                                          {gpu::BINDING_CAMERA, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, both},
                                          {gpu::BINDING_DIRECTIONAL, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, both},
                                          {gpu::BINDING_POINTS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, both},
                                          {gpu::BINDING_SPOT, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, both},
                                      });
    const VkShaderStageFlags fragment = VK_SHADER_STAGE_FRAGMENT_BIT;
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    material_layout_ = vk::create_set_layout(
        device, {
                    {gpu::BINDING_MATERIAL, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, fragment},
                    {gpu::BINDING_DIFFUSE_MAP, sampled, fragment},
                    {gpu::BINDING_SPECULAR_MAP, sampled, fragment},
                    {gpu::BINDING_NORMAL_MAP, sampled, fragment},
                    {gpu::BINDING_EMISSIVE_MAP, sampled, fragment},
                });
    // One layout for both pipelines, so set 0 stays bound across them (layouts are compatible
    // only with identical push-constant ranges).
    static_assert(sizeof(gpu::DrawPush) >= sizeof(gpu::CubePush));
    layout_ = create_pipeline_layout(device, {frame_layout_, material_layout_}, sizeof(gpu::DrawPush));

    // Per frame in flight: one uniform buffer holding the four blocks, and the set pointing at them.
    VkDeviceSize alignment = context.properties.limits.minUniformBufferOffsetAlignment;
    const VkDeviceSize block_sizes[4] = {sizeof(gpu::CameraBlock), sizeof(gpu::DirectionalBlock),
                                         sizeof(gpu::PointLightsBlock), sizeof(gpu::SpotBlock)};
    VkDeviceSize total = 0;
    for (int i = 0; i < 4; ++i) {
        block_offsets_[i] = total;
        total = align_up(total + block_sizes[i], alignment);
    }
    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 4 * gpu::FRAMES_IN_FLIGHT};
    VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pool_info.maxSets = gpu::FRAMES_IN_FLIGHT;
    pool_info.poolSizeCount = 1;
    pool_info.pPoolSizes = &size;
    VK_CHECK(vkCreateDescriptorPool(device, &pool_info, nullptr, &pool_));

    VkCommandPoolCreateInfo command_pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    command_pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    command_pool_info.queueFamilyIndex = context.queue_family;
    VK_CHECK(vkCreateCommandPool(device, &command_pool_info, nullptr, &command_pool_));

    vk::DescriptorWriter writer;
    for (FrameData& frame : frames_) {
        frame.uniforms =
            vk::Buffer(context, total, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                       VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
        frame.set = vk::allocate_set(device, pool_, frame_layout_);
        VkBuffer buffer = frame.uniforms.handle();
        writer.uniform_buffer(gpu::BINDING_CAMERA, buffer, block_offsets_[0], block_sizes[0])
            .uniform_buffer(gpu::BINDING_DIRECTIONAL, buffer, block_offsets_[1], block_sizes[1])
            .uniform_buffer(gpu::BINDING_POINTS, buffer, block_offsets_[2], block_sizes[2])
            .uniform_buffer(gpu::BINDING_SPOT, buffer, block_offsets_[3], block_sizes[3])
            .write(device, frame.set);

        VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        alloc.commandPool = command_pool_;
        alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        alloc.commandBufferCount = 1;
        VK_CHECK(vkAllocateCommandBuffers(device, &alloc, &frame.cmd));
        VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        fence_info.flags = VK_FENCE_CREATE_SIGNALED_BIT;
        VK_CHECK(vkCreateFence(device, &fence_info, nullptr, &frame.fence));
    }
}

Renderer::~Renderer() {
    VkDevice device = context_.device;
    vkDeviceWaitIdle(device);
    for (FrameData& frame : frames_)
        vkDestroyFence(device, frame.fence, nullptr);
    vkDestroyCommandPool(device, command_pool_, nullptr);
    vkDestroyDescriptorPool(device, pool_, nullptr);
    destroy_lit_pipelines();
    vkDestroyPipeline(device, cube_pipeline_, nullptr);
    vkDestroyPipelineLayout(device, layout_, nullptr);
    vkDestroyDescriptorSetLayout(device, frame_layout_, nullptr);
    vkDestroyDescriptorSetLayout(device, material_layout_, nullptr);
}

VkPipeline Renderer::lit_pipeline(const LitVariant& variant) {
    if (auto it = lit_pipelines_.find(variant); it != lit_pipelines_.end())
        return it->second;
    VkPipeline pipeline = create_lit_pipeline(variant);
    lit_pipelines_.emplace(variant, pipeline);
    return pipeline;
}

VkPipeline Renderer::create_lit_pipeline(const LitVariant& variant) const {
    vk::GraphicsPipelineDesc desc;
    desc.vertex_spirv = spv_phong_vert;
    desc.fragment_spirv = spv_phong_frag;
    if (!reloaded_vertex_spirv_.empty()) {
        desc.vertex_spirv = reloaded_vertex_spirv_;
        desc.fragment_spirv = reloaded_fragment_spirv_;
    }
    const scene::AlphaMode alpha_mode = variant.alpha_mode;
    desc.constants = {{gpu::SPEC_ALPHA_MASK, alpha_mode == scene::AlphaMode::Mask ? 1u : 0u},
                      {gpu::SPEC_POINT_LIGHTS, variant.point_lights},
                      {gpu::SPEC_DEBUG_VIEW, variant.debug_view},
                      {gpu::SPEC_SHADING, variant.shading},
                      {gpu::SPEC_LIGHT_KINDS, variant.light_kinds},
                      {gpu::SPEC_MATERIAL, variant.material}};
    desc.vertex_bindings = {{0, sizeof(scene::Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    desc.vertex_attributes = lit_attributes();
    desc.layout = layout_;
    desc.color_format = color_format_;
    desc.depth_format = DEPTH_FORMAT;
    desc.alpha_blend = alpha_mode == scene::AlphaMode::Blend;
    desc.depth_write =
        alpha_mode != scene::AlphaMode::Blend; // blended surfaces must not hide what lies behind
    return vk::create_graphics_pipeline(context_, cache_.handle(), desc);
}

void Renderer::destroy_lit_pipelines() {
    for (auto& [key, pipeline] : lit_pipelines_)
        vkDestroyPipeline(context_.device, pipeline, nullptr);
    lit_pipelines_.clear();
}

void Renderer::reload_lit_shaders(std::vector<uint32_t> vertex_spirv, std::vector<uint32_t> fragment_spirv) {
    std::swap(reloaded_vertex_spirv_, vertex_spirv);
    std::swap(reloaded_fragment_spirv_, fragment_spirv);
    std::map<LitVariant, VkPipeline> rebuilt;
    try {
        for (const auto& [variant, old] : lit_pipelines_)
            rebuilt.emplace(variant, create_lit_pipeline(variant));
    } catch (const vk::VulkanError&) {
        for (auto& [key, pipeline] : rebuilt)
            vkDestroyPipeline(context_.device, pipeline, nullptr);
        std::swap(reloaded_vertex_spirv_, vertex_spirv); // back to the shaders that worked
        std::swap(reloaded_fragment_spirv_, fragment_spirv);
        throw;
    }
    wait_idle();
    destroy_lit_pipelines();
    lit_pipelines_ = std::move(rebuilt);
}

void Renderer::create_cube() {
    // 36 vertices of a unit cube centred at the origin, counter-clockwise from outside.
    static const float corners[8][3] = {{-0.5f, -0.5f, -0.5f}, {0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, -0.5f},
                                        {-0.5f, 0.5f, -0.5f},  {-0.5f, -0.5f, 0.5f}, {0.5f, -0.5f, 0.5f},
                                        {0.5f, 0.5f, 0.5f},    {-0.5f, 0.5f, 0.5f}};
    static const uint8_t faces[6][4] = {{4, 5, 6, 7}, {1, 0, 3, 2}, {5, 1, 2, 6},
                                        {0, 4, 7, 3}, {7, 6, 2, 3}, {0, 1, 5, 4}};
    std::vector<float> positions;
    for (const auto& face : faces) {
        for (int corner : {0, 1, 2, 0, 2, 3})
            positions.insert(positions.end(), corners[face[corner]], corners[face[corner]] + 3);
    }
    cube_vertices_ = vk::Buffer(context_, positions.size() * sizeof(float), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    std::memcpy(cube_vertices_.mapped(), positions.data(), positions.size() * sizeof(float));

    vk::GraphicsPipelineDesc desc;
    desc.vertex_spirv = spv_light_cube_vert;
    desc.fragment_spirv = spv_light_cube_frag;
    desc.vertex_bindings = {{0, 3 * sizeof(float), VK_VERTEX_INPUT_RATE_VERTEX}};
    desc.vertex_attributes = {{gpu::ATTR_POSITION, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}};
    desc.layout = layout_;
    desc.color_format = color_format_;
    desc.depth_format = DEPTH_FORMAT;
    cube_pipeline_ = vk::create_graphics_pipeline(context_, cache_.handle(), desc);
}

void Renderer::set_model(const scene::Model& model, const GpuModel& gpu_model,
                         const scene::FrameState& expected) {
    model_ = &model;
    gpu_model_ = &gpu_model;
    opaque_draws_.clear();
    blend_draws_.clear();
    for (const scene::Draw& draw : model.draws) {
        const scene::Primitive& primitive = model.primitives[draw.primitive];
        glm::vec3 lo(1e30f), hi(-1e30f);
        for (uint32_t i = 0; i < primitive.index_count; ++i) {
            const auto& p = model
                                .vertices[static_cast<size_t>(
                                    static_cast<int64_t>(model.indices[primitive.first_index + i]) +
                                    primitive.vertex_offset)]
                                .position;
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        PreparedDraw prepared{draw_push(draw.world), draw.primitive, primitive.material, draw.mirrored,
                              glm::vec3(draw.world * glm::vec4((lo + hi) * 0.5f, 1.0f))};
        const GpuMaterial& material = gpu_model.materials()[primitive.material];
        (material.alpha_mode == scene::AlphaMode::Blend ? blend_draws_ : opaque_draws_).push_back(prepared);
        lit_pipeline(LitVariant(material, expected));
    }
    // Opaque before masked (early depth first), then grouped by material to save rebinds.
    std::stable_sort(
        opaque_draws_.begin(), opaque_draws_.end(), [&](const PreparedDraw& a, const PreparedDraw& b) {
            auto key = [&](const PreparedDraw& d) {
                return std::pair(gpu_model.materials()[d.material].alpha_mode == scene::AlphaMode::Mask,
                                 d.material);
            };
            return key(a) < key(b);
        });
    if (!cube_pipeline_)
        create_cube();
}

VkCommandBuffer Renderer::begin_frame(uint32_t slot) {
    FrameData& frame = frames_[slot];
    VK_CHECK(vkWaitForFences(context_.device, 1, &frame.fence, VK_TRUE, UINT64_MAX));
    VK_CHECK(vkResetCommandBuffer(frame.cmd, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(frame.cmd, &begin));
    return frame.cmd;
}

DrawStats Renderer::record(VkCommandBuffer cmd, uint32_t slot, const Target& target,
                           const scene::FrameState& state, bool light_cubes) {
    FrameData& frame = frames_[slot];
    auto* mapped = static_cast<uint8_t*>(frame.uniforms.mapped());
    std::memcpy(mapped + block_offsets_[0], &state.camera, sizeof(state.camera));
    std::memcpy(mapped + block_offsets_[1], &state.directional, sizeof(state.directional));
    std::memcpy(mapped + block_offsets_[2], &state.points, sizeof(state.points));
    std::memcpy(mapped + block_offsets_[3], &state.spot, sizeof(state.spot));

    vk::transition(cmd, target.color_image, VK_IMAGE_ASPECT_COLOR_BIT,
                   {target.color_layout, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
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

    DrawStats stats;
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, gpu::SET_FRAME, 1, &frame.set, 0,
                            nullptr);
    VkDeviceSize zero = 0;
    VkBuffer vertex_buffer = gpu_model_->vertices().handle();
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer, &zero);
    vkCmdBindIndexBuffer(cmd, gpu_model_->indices().handle(), 0, VK_INDEX_TYPE_UINT32);

    // Blended draws, back to front from the camera (the vector keeps its capacity: no allocation).
    glm::vec3 eye(state.camera.position);
    std::sort(blend_draws_.begin(), blend_draws_.end(), [&](const PreparedDraw& a, const PreparedDraw& b) {
        return glm::dot(a.center - eye, a.center - eye) > glm::dot(b.center - eye, b.center - eye);
    });
    VkPipeline bound = VK_NULL_HANDLE;
    uint32_t bound_material = UINT32_MAX;
    for (const auto* list : {&opaque_draws_, &blend_draws_}) {
        for (const PreparedDraw& draw : *list) {
            const GpuMaterial& material = gpu_model_->materials()[draw.material];
            VkPipeline pipeline = lit_pipeline(LitVariant(material, state));
            if (pipeline != bound) {
                vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
                bound = pipeline;
            }
            if (draw.material != bound_material) {
                vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, gpu::SET_MATERIAL, 1,
                                        &material.set, 0, nullptr);
                bound_material = draw.material;
            }
            vkCmdSetCullMode(cmd, material.double_sided() ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT);
            // glTF front faces are counter-clockwise; the projection's Y flip keeps that true in
            // Vulkan's framebuffer space, and a mirroring world matrix reverses it.
            vkCmdSetFrontFace(cmd, draw.mirrored ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE);
            vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                               sizeof(draw.push), &draw.push);
            const scene::Primitive& primitive = model_->primitives[draw.primitive];
            vkCmdDrawIndexed(cmd, primitive.index_count, 1, primitive.first_index, primitive.vertex_offset,
                             0);
            ++stats.draw_calls;
            stats.triangles += primitive.index_count / 3;
        }
    }

    if (light_cubes && state.points.count.x > 0) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, cube_pipeline_);
        vkCmdSetCullMode(cmd, VK_CULL_MODE_BACK_BIT);
        vkCmdSetFrontFace(cmd, VK_FRONT_FACE_COUNTER_CLOCKWISE);
        VkBuffer cube_buffer = cube_vertices_.handle();
        vkCmdBindVertexBuffers(cmd, 0, 1, &cube_buffer, &zero);
        for (uint32_t i = 0; i < state.points.count.x; ++i) {
            const gpu::PointLight& light = state.points.lights[i];
            gpu::CubePush push{};
            push.model = glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(light.position)),
                                    glm::vec3(LIGHT_CUBE_SIZE));
            push.color = {glm::vec3(light.diffuse), 1.0f};
            vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                               sizeof(push), &push);
            vkCmdDraw(cmd, 36, 1, 0, 0);
            ++stats.draw_calls;
            stats.triangles += 12;
        }
    }
    vkCmdEndRendering(cmd);
    return stats;
}

void Renderer::submit(uint32_t slot, VkSemaphore wait, VkSemaphore signal) {
    FrameData& frame = frames_[slot];
    VK_CHECK(vkEndCommandBuffer(frame.cmd));
    VK_CHECK(vkResetFences(context_.device, 1, &frame.fence));
    VkCommandBufferSubmitInfo cmd_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmd_info.commandBuffer = frame.cmd;
    VkSemaphoreSubmitInfo wait_info{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    wait_info.semaphore = wait;
    wait_info.stageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    VkSemaphoreSubmitInfo signal_info{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    signal_info.semaphore = signal;
    signal_info.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.waitSemaphoreInfoCount = wait ? 1 : 0;
    submit.pWaitSemaphoreInfos = &wait_info;
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmd_info;
    submit.signalSemaphoreInfoCount = signal ? 1 : 0;
    submit.pSignalSemaphoreInfos = &signal_info;
    VK_CHECK(vkQueueSubmit2(context_.queue, 1, &submit, frame.fence));
}

void Renderer::wait_idle() {
    for (FrameData& frame : frames_)
        VK_CHECK(vkWaitForFences(context_.device, 1, &frame.fence, VK_TRUE, UINT64_MAX));
}

} // namespace render
