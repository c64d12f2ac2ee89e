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
    // Uploads the current ImGui context's font atlas; draws inside the frame's own rendering
    // (render::Renderer's overlay), so its pipeline has that rendering's colour and depth formats
    // and sample count. A rendering pass of its own would load and store the whole target again,
    // which costs lavapipe 15-50 ms a frame at 1280x720 (BENCHMARKS.md, issue 16).
    PanelRenderer(const vk::Context& context, vk::PipelineCache& cache, VkFormat color_format,
                  VkFormat depth_format, VkSampleCountFlagBits samples);

    // Records the draw data into the rendering begun on `cmd` (of `extent`), blended over what is
    // drawn, without depth test. `slot` is the frame slot: its vertex buffers are reused only once
    // the slot's previous frame is done.
    void record(VkCommandBuffer cmd, uint32_t slot, VkExtent2D extent, const ImDrawData& draw_data);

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
