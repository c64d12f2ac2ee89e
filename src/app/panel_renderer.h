// Draws Dear ImGui's triangles (the viewer's panel) over a rendered frame, with dynamic rendering.
// Written for vkphong rather than taken from the backend libimgui-dev 1.86 ships: that backend
// builds its pipeline for a VkRenderPass, which vkphong does not have (its frames use dynamic
// rendering, so pipelines depend only on the target format).
#pragma once
#include <array>
#include <vector>

#include <imgui.h>
#include <vulkan/vulkan.h>

#include "interface.h"
#include "vk/context.h"
#include "vk/owned.h"
#include "vk/pipeline.h"
#include "vk/resources.h"

namespace app {

class PanelRenderer {
public:
    // Uploads the current ImGui context's font atlas; draws single-sampled, without depth, into
    // images of `color_format` (the frame's resolved target).
    PanelRenderer(const vk::Context& context, vk::PipelineCache& cache, VkFormat color_format);

    // Records the draw data over the frame in `image` (of `extent`, in COLOR_ATTACHMENT_OPTIMAL
    // after the frame's rendering and MSAA resolve), blended over what is there, in a rendering of
    // its own whose render area is only the panel's clip rectangles (draw_area): lavapipe then
    // touches only the tiles under the panel, not the whole target (BENCHMARKS.md, the panel). The
    // opaque rectangles plan_panel_clears picks are cleared at its start instead of drawn.
    // `slot` is the frame slot: its vertex buffers are reused only once the slot's previous frame
    // is done.
    void record(VkCommandBuffer cmd, uint32_t slot, VkImage image, VkImageView view, VkExtent2D extent,
                const ImDrawData& draw_data);

private:
    struct Geometry {
        vk::Buffer vertices; // host-visible, grown as the panel needs
        vk::Buffer indices;
    };
    void upload(Geometry& geometry, const ImDrawData& draw_data, const std::vector<uint32_t>& cleared_indices);

    const vk::Context& context_;
    vk::Image font_;
    vk::OwnedSampler sampler_;
    vk::OwnedDescriptorSetLayout set_layout_;
    vk::OwnedDescriptorPool pool_;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
    vk::OwnedPipelineLayout layout_;
    vk::OwnedPipeline pipeline_;
    std::array<Geometry, gpu::FRAMES_IN_FLIGHT> geometry_;
    ImVec2 white_uv_; // the font atlas's white pixel: what untextured triangles sample
};

} // namespace app
