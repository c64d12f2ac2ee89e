#include "app/panel_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>

#include <imgui.h>

#include "app/panel_clears.h"
#include "render/image_upload.h"
#include "vk/check.h"
#include "vk/descriptors.h"

// SPIR-V compiled at build time from shaders_glsl/ (glslangValidator --vn).
#include "panel.frag.h"
#include "panel.vert.h"

namespace app {
namespace {

struct PanelPush {
    float scale[2];
    float translate[2];
};

vk::Image upload_font(const vk::Context& context) {
    unsigned char* pixels = nullptr;
    int width = 0, height = 0;
    ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
    const VkExtent2D extent{uint32_t(width), uint32_t(height)};
    vk::Image font(context, {extent, VK_FORMAT_R8G8B8A8_UNORM, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                             VK_IMAGE_ASPECT_COLOR_BIT, 1});
    const size_t bytes = size_t(width) * size_t(height) * 4;
    vk::Buffer staging(context, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                       VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    render::upload_levels(context, staging, font,
                          [pixels](uint8_t* out, size_t offset, size_t size) { std::memcpy(out, pixels + offset, size); });
    return font;
}

vk::OwnedSampler create_linear_sampler(VkDevice device) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = VK_FILTER_LINEAR;
    info.minFilter = VK_FILTER_LINEAR;
    info.addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    info.addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    VkSampler sampler = VK_NULL_HANDLE;
    VK_CHECK(vkCreateSampler(device, &info, nullptr, &sampler));
    return {device, sampler};
}

// A host-visible buffer of at least `bytes`, replaced by one half as large again when too small.
void ensure_size(const vk::Context& context, vk::Buffer& buffer, VkDeviceSize bytes, VkBufferUsageFlags usage) {
    if (buffer.handle() != VK_NULL_HANDLE && buffer.size() >= bytes)
        return;
    buffer = vk::Buffer(context, std::max<VkDeviceSize>(bytes + bytes / 2, 64 * 1024), usage,
                        VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
}

// The union of the draw commands' clip rectangles: all the panel can touch, the render area.
std::optional<VkRect2D> draw_area(const ImDrawData& draw_data, VkExtent2D extent) {
    const PanelPixels pixels(draw_data);
    int32_t x0 = INT32_MAX, y0 = INT32_MAX, x1 = 0, y1 = 0;
    for (int i = 0; i < draw_data.CmdListsCount; ++i) {
        for (const ImDrawCmd& command : draw_data.CmdLists[i]->CmdBuffer) {
            if (std::optional<VkRect2D> rect = clip_rect(command, pixels, extent)) {
                x0 = std::min(x0, rect->offset.x);
                y0 = std::min(y0, rect->offset.y);
                x1 = std::max(x1, rect->offset.x + int32_t(rect->extent.width));
                y1 = std::max(y1, rect->offset.y + int32_t(rect->extent.height));
            }
        }
    }
    if (x1 <= x0 || y1 <= y0)
        return std::nullopt;
    return VkRect2D{{x0, y0}, {uint32_t(x1 - x0), uint32_t(y1 - y0)}};
}

} // namespace

PanelRenderer::PanelRenderer(const vk::Context& context, vk::PipelineCache& cache, VkFormat color_format)
    : context_(context), font_(upload_font(context)), sampler_(create_linear_sampler(context.device())),
      set_layout_(vk::create_set_layout(
          context.device(), {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}})),
      pool_(vk::create_descriptor_pool(context.device(), 1, {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1}})), set_(vk::allocate_set(context.device(), pool_.get(), set_layout_.get())),
      layout_(vk::create_pipeline_layout(context.device(), {set_layout_.get()},
                                         {VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(PanelPush)})) {
    vk::DescriptorWriter().sampled_image(0, font_.view(), sampler_.get()).write(context.device(), set_);
    vk::GraphicsPipelineDesc desc;
    desc.vertex_spirv = spv_panel_vert;
    desc.fragment_spirv = spv_panel_frag;
    desc.vertex_bindings = {{0, sizeof(ImDrawVert), VK_VERTEX_INPUT_RATE_VERTEX}};
    desc.vertex_attributes = {{0, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(ImDrawVert, pos)},
                              {1, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(ImDrawVert, uv)},
                              {2, 0, VK_FORMAT_R8G8B8A8_UNORM, offsetof(ImDrawVert, col)}};
    desc.layout = layout_.get();
    desc.color_format = color_format;
    desc.depth_test = false; // no depth attachment: the panel lies over everything
    desc.depth_write = false;
    desc.alpha_blend = true;
    pipeline_ = vk::create_graphics_pipeline(context, cache.handle(), desc);
    ImGui::GetIO().Fonts->SetTexID(reinterpret_cast<ImTextureID>(set_));
    white_uv_ = ImGui::GetIO().Fonts->TexUvWhitePixel;
}

void PanelRenderer::upload(Geometry& geometry, const ImDrawData& draw_data, const std::vector<uint32_t>& cleared) {
    ensure_size(context_, geometry.vertices, VkDeviceSize(draw_data.TotalVtxCount) * sizeof(ImDrawVert),
                VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    ensure_size(context_, geometry.indices, VkDeviceSize(draw_data.TotalIdxCount) * sizeof(ImDrawIdx),
                VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    auto* vertices = static_cast<ImDrawVert*>(geometry.vertices.mapped());
    auto* indices = static_cast<ImDrawIdx*>(geometry.indices.mapped());
    for (int i = 0; i < draw_data.CmdListsCount; ++i) {
        const ImDrawList& list = *draw_data.CmdLists[i];
        std::memcpy(vertices, list.VtxBuffer.Data, size_t(list.VtxBuffer.Size) * sizeof(ImDrawVert));
        std::memcpy(indices, list.IdxBuffer.Data, size_t(list.IdxBuffer.Size) * sizeof(ImDrawIdx));
        vertices += list.VtxBuffer.Size;
        indices += list.IdxBuffer.Size;
    }
    // A cleared rectangle's two triangles become points, which draw nothing.
    auto* all_indices = static_cast<ImDrawIdx*>(geometry.indices.mapped());
    for (uint32_t first : cleared)
        std::fill_n(all_indices + first, 6, all_indices[first]);
}

void PanelRenderer::record(VkCommandBuffer cmd, uint32_t slot, VkImage image, VkImageView view, VkExtent2D extent,
                           const ImDrawData& draw_data) {
    const std::optional<VkRect2D> area = draw_area(draw_data, extent);
    if (draw_data.TotalVtxCount == 0 || !area)
        return;
    Geometry& geometry = geometry_[slot];
    const PanelClearPlan plan = plan_panel_clears(draw_data, extent, white_uv_);
    upload(geometry, draw_data, plan.cleared_indices);

    // The frame's rendering (and its resolve) wrote the image; the panel blends over it.
    vk::transition(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                   {VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                    VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});
    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = view;
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = *area;
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &color;
    vkCmdBeginRendering(cmd, &rendering);
    for (const PanelClear& clear : plan.clears) {
        VkClearAttachment attachment{VK_IMAGE_ASPECT_COLOR_BIT, 0, {}};
        attachment.clearValue.color = clear.colour;
        const VkClearRect rect{clear.rect, 0, 1};
        vkCmdClearAttachments(cmd, 1, &attachment, 1, &rect);
    }

    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &set_, 0, nullptr);
    VkBuffer vertex_buffer = geometry.vertices.handle();
    VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer, &zero);
    vkCmdBindIndexBuffer(cmd, geometry.indices.handle(), 0,
                         sizeof(ImDrawIdx) == 2 ? VK_INDEX_TYPE_UINT16 : VK_INDEX_TYPE_UINT32);
    vkCmdSetCullMode(cmd, VK_CULL_MODE_NONE);
    vkCmdSetFrontFace(cmd, VK_FRONT_FACE_COUNTER_CLOCKWISE);
    // The display's coordinates over the whole target (times FramebufferScale on a HiDPI screen);
    // the scissors keep to the area.
    VkViewport viewport{0, 0, float(extent.width), float(extent.height), 0, 1};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    const ImVec2 origin = draw_data.DisplayPos;
    PanelPush push{{2.0f / draw_data.DisplaySize.x, 2.0f / draw_data.DisplaySize.y}, {}};
    push.translate[0] = -1.0f - origin.x * push.scale[0];
    push.translate[1] = -1.0f - origin.y * push.scale[1];
    vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(push), &push);

    const PanelPixels pixels(draw_data);
    uint32_t first_vertex = 0, first_index = 0;
    for (int i = 0; i < draw_data.CmdListsCount; ++i) {
        const ImDrawList& list = *draw_data.CmdLists[i];
        for (const ImDrawCmd& command : list.CmdBuffer) {
            std::optional<VkRect2D> scissor = clip_rect(command, pixels, extent);
            if (!scissor)
                continue;
            vkCmdSetScissor(cmd, 0, 1, &*scissor);
            vkCmdDrawIndexed(cmd, command.ElemCount, 1, first_index + command.IdxOffset,
                             int32_t(first_vertex + command.VtxOffset), 0);
        }
        first_vertex += uint32_t(list.VtxBuffer.Size);
        first_index += uint32_t(list.IdxBuffer.Size);
    }
    vkCmdEndRendering(cmd);
}

} // namespace app
