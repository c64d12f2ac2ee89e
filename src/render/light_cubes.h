// The small unlit cube drawn at each point light, in the light's diffuse colour (the original's lamp).
#pragma once
#include <cstdint>

#include "interface.h"
#include "render/draw_list.h"
#include "vk/context.h"
#include "vk/owned.h"
#include "vk/pipeline.h"
#include "vk/resources.h"

namespace render {

class LightCubes {
public:
    // `layout` is the renderer's pipeline layout (the cube's push constants fit the lit ones').
    LightCubes(const vk::Context& context, vk::PipelineCache& cache, VkPipelineLayout layout,
               VkFormat color_format, VkFormat depth_format, VkSampleCountFlagBits samples);

    // Draws a cube of edge `size` at each of the first `count` lights, inside the frame's rendering.
    void record(VkCommandBuffer cmd, const gpu::PointLightsBlock& points, uint32_t count, float size,
                DrawStats& stats) const;

private:
    VkPipelineLayout layout_;
    vk::Buffer vertices_;
    vk::OwnedPipeline pipeline_;
};

} // namespace render
