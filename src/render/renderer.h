// render::Renderer: the Phong and light-cube pipelines, the per-frame uniform blocks (set 0) and
// the recording of one frame into any colour + depth target (window or offscreen: dynamic
// rendering makes the pipelines depend only on the formats).
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <vector>

#include "interface.h"
#include "render/gpu_model.h"
#include "scene/model.h"
#include "scene/scene_config.h"
#include "vk/context.h"
#include "vk/pipeline.h"
#include "vk/resources.h"

namespace render {

// Where a frame is drawn. The renderer moves the colour image from `color_layout` to
// COLOR_ATTACHMENT_OPTIMAL and leaves it there; the caller transitions it for present or copy.
struct Target {
    VkImage color_image = VK_NULL_HANDLE;
    VkImageView color_view = VK_NULL_HANDLE;
    VkImageLayout color_layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImage depth_image = VK_NULL_HANDLE;
    VkImageView depth_view = VK_NULL_HANDLE;
    VkExtent2D extent{};
};

// What a lit pipeline is specialised for (the SPEC_* constants of shaders_glsl/interface.h).
struct LitVariant {
    scene::AlphaMode alpha_mode = scene::AlphaMode::Opaque;
    uint32_t material = 0; // gpu::MATERIAL_* bits
    // From the frame: the lights that are on, the shading model and the debug view.
    uint32_t point_lights = 0;
    uint32_t light_kinds = 0; // gpu::LIGHT_* bits
    uint32_t shading = gpu::SHADING_PHONG;
    uint32_t debug_view = gpu::DEBUG_NONE;

    LitVariant(const GpuMaterial& material, const scene::FrameState& frame);
    auto operator<=>(const LitVariant&) const = default;
};

struct DrawStats {
    uint32_t draw_calls = 0;
    uint64_t triangles = 0;
};

class Renderer {
public:
    static constexpr VkFormat DEPTH_FORMAT = VK_FORMAT_D32_SFLOAT;

    Renderer(const vk::Context& context, vk::PipelineCache& cache, VkFormat color_format);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    VkDescriptorSetLayout material_layout() const { return material_layout_; }

    // Prepares the draw order for a model (opaque and masked first, by material; blended ones
    // sorted back to front each frame) and creates the pipelines its materials need for frames
    // like `expected`. Other frames (a light toggled, another debug view) create theirs on first
    // use, once each.
    void set_model(const scene::Model& model, const GpuModel& gpu_model, const scene::FrameState& expected);

    // Replaces the lit pipelines' shaders (the viewer's hot reload). The pipelines in use are
    // rebuilt at once; if that fails the old shaders and pipelines stay and VulkanError is thrown.
    void reload_lit_shaders(std::vector<uint32_t> vertex_spirv, std::vector<uint32_t> fragment_spirv);

    // Waits until frame slot `slot` is free, then begins its command buffer.
    VkCommandBuffer begin_frame(uint32_t slot);
    // Writes the uniform blocks (one memcpy each) and records the draws into the target.
    DrawStats record(VkCommandBuffer cmd, uint32_t slot, const Target& target, const scene::FrameState& frame,
                     bool light_cubes);
    // Ends and submits the slot's command buffer; semaphores are optional (the viewer's).
    void submit(uint32_t slot, VkSemaphore wait = VK_NULL_HANDLE, VkSemaphore signal = VK_NULL_HANDLE);
    // Waits for every frame slot.
    void wait_idle();

private:
    // Created on first use. The alpha mode also sets the fixed-function state: blending and no
    // depth writes for Blend.
    VkPipeline lit_pipeline(const LitVariant& variant);
    VkPipeline create_lit_pipeline(const LitVariant& variant) const;
    void destroy_lit_pipelines();
    void create_cube();

    struct FrameData {
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        VkFence fence = VK_NULL_HANDLE;
        vk::Buffer uniforms; // camera, directional, points, spot blocks; persistently mapped
        VkDescriptorSet set = VK_NULL_HANDLE;
    };
    struct PreparedDraw {
        gpu::DrawPush push;
        uint32_t primitive;
        uint32_t material;
        bool mirrored;
        glm::vec3 center; // world-space centre, for sorting blended draws
    };

    const vk::Context& context_;
    vk::PipelineCache& cache_;
    VkFormat color_format_;
    VkDescriptorSetLayout frame_layout_ = VK_NULL_HANDLE;
    VkDescriptorSetLayout material_layout_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE; // lit and light-cube pipelines
    std::map<LitVariant, VkPipeline> lit_pipelines_;
    std::vector<uint32_t> reloaded_vertex_spirv_; // empty: the embedded shaders
    std::vector<uint32_t> reloaded_fragment_spirv_;
    VkPipeline cube_pipeline_ = VK_NULL_HANDLE;
    vk::Buffer cube_vertices_;
    VkDescriptorPool pool_ = VK_NULL_HANDLE;
    VkCommandPool command_pool_ = VK_NULL_HANDLE;
    std::array<VkDeviceSize, 4> block_offsets_{};
    std::array<FrameData, gpu::FRAMES_IN_FLIGHT> frames_;

    const scene::Model* model_ = nullptr;
    const GpuModel* gpu_model_ = nullptr;
    std::vector<PreparedDraw> opaque_draws_;
    std::vector<PreparedDraw> blend_draws_;
};

} // namespace render
