// Draws Dear ImGui's triangles (the viewer's panel) over a rendered frame, with dynamic rendering.
// Written for vkphong rather than taken from the backend libimgui-dev 1.86 ships: that backend
// builds its pipeline for a VkRenderPass, which vkphong does not have (its frames use dynamic
// rendering, so pipelines depend only on the target format).
#pragma once
#include <array>

#include <vulkan/vulkan.h>

#include "interface.h"
#include "vk/context.h"
#include "vk/owned.h"
#include "vk/pipeline.h"
#include "vk/resources.h"

struct ImDrawData;

namespace app {

class PanelRenderer {
public:
    // Uploads the current ImGui context's font atlas; draws into single-sampled `color_format` targets.
    PanelRenderer(const vk::Context& context, vk::PipelineCache& cache, VkFormat color_format);

    // Records the draw data into `color_view` (in COLOR_ATTACHMENT_OPTIMAL after the frame's own
    // rendering), keeping what is there. `slot` is the frame slot: its vertex buffers are reused
    // only once the slot's previous frame is done.
    void record(VkCommandBuffer cmd, uint32_t slot, VkImage color_image, VkImageView color_view, VkExtent2D extent,
                const ImDrawData& draw_data);

private:
    struct Geometry {
        vk::Buffer vertices; // host-visible, grown as the panel needs
        vk::Buffer indices;
    };
    void upload(Geometry& geometry, const ImDrawData& draw_data);

    const vk::Context& context_;
    vk::Image font_;
    vk::OwnedSampler sampler_;
    vk::OwnedDescriptorSetLayout set_layout_;
    vk::OwnedDescriptorPool pool_;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
    vk::OwnedPipelineLayout layout_;
    vk::OwnedPipeline pipeline_;
    std::array<Geometry, gpu::FRAMES_IN_FLIGHT> geometry_;
};

} // namespace app
