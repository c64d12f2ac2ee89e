#include "render/light_cubes.h"

#include <cstring>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

// SPIR-V compiled at build time from shaders_glsl/ (glslangValidator --vn).
#include "light_cube.frag.h"
#include "light_cube.vert.h"

namespace render {
namespace {

constexpr uint32_t CUBE_VERTICES = 36;

// The 36 vertices of a unit cube centred at the origin, counter-clockwise from outside.
std::vector<float> cube_positions() {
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
    return positions;
}

} // namespace

LightCubes::LightCubes(const vk::Context& context, vk::PipelineCache& cache, VkPipelineLayout layout,
                       VkFormat color_format, VkFormat depth_format, VkSampleCountFlagBits samples)
    : layout_(layout) {
    std::vector<float> positions = cube_positions();
    vertices_ = vk::Buffer(context, positions.size() * sizeof(float), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                           VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    std::memcpy(vertices_.mapped(), positions.data(), positions.size() * sizeof(float));

    vk::GraphicsPipelineDesc desc;
    desc.vertex_spirv = spv_light_cube_vert;
    desc.fragment_spirv = spv_light_cube_frag;
    desc.vertex_bindings = {{0, 3 * sizeof(float), VK_VERTEX_INPUT_RATE_VERTEX}};
    desc.vertex_attributes = {{gpu::ATTR_POSITION, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}};
    desc.layout = layout;
    desc.color_format = color_format;
    desc.depth_format = depth_format;
    desc.samples = samples;
    pipeline_ = vk::create_graphics_pipeline(context, cache.handle(), desc);
}

void LightCubes::record(VkCommandBuffer cmd, const gpu::PointLightsBlock& points, uint32_t count, float size,
                        DrawStats& stats) const {
    if (count == 0)
        return;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
    vkCmdSetCullMode(cmd, VK_CULL_MODE_BACK_BIT);
    vkCmdSetFrontFace(cmd, VK_FRONT_FACE_COUNTER_CLOCKWISE);
    VkBuffer buffer = vertices_.handle();
    VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &buffer, &zero);
    for (uint32_t i = 0; i < count; ++i) {
        const gpu::PointLight& light = points.lights[i];
        gpu::CubePush push{};
        push.model = glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(light.position)),
                                glm::vec3(size));
        push.color = {glm::vec3(light.diffuse), 1.0f};
        vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                           sizeof(push), &push);
        vkCmdDraw(cmd, CUBE_VERTICES, 1, 0, 0);
        ++stats.draw_calls;
        stats.triangles += CUBE_VERTICES / 3;
    }
}

} // namespace render
