// render::Renderer: records one frame of a model into any colour + depth target (window or
// offscreen: dynamic rendering makes the pipelines depend only on the formats). It owns the
// pipeline layout and the per-frame uniform blocks (set 0), and puts together the parts that
// do the rest: the frame ring, the lit pipelines, the draw list and the light cubes.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "interface.h"
#include "render/draw_list.h"
#include "render/environment.h"
#include "render/frame_ring.h"
#include "render/gpu_model.h"
#include "render/joint_buffer.h"
#include "render/light_cubes.h"
#include "render/lit_pipelines.h"
#include "render/morph_buffers.h"
#include "render/reloaded_shaders.h"
#include "render/shadow_maps.h"
#include "scene/eval/frame_state.h"
#include "scene/model.h"
#include "vk/context.h"
#include "vk/owned.h"
#include "vk/pipeline.h"
#include "vk/resources.h"

namespace render {

// Where a frame is drawn. Its colour image's contents are not kept between frames: each frame
// starts it from UNDEFINED and clears it. The renderer leaves it in COLOR_ATTACHMENT_OPTIMAL; the
// caller transitions it for present or copy. With MSAA the frame is drawn into `msaa_image` (and a
// depth image of the same sample count) and resolved into the colour image at the end.
struct Target {
    VkImage color_image = VK_NULL_HANDLE;
    VkImageView color_view = VK_NULL_HANDLE;
    VkImage depth_image = VK_NULL_HANDLE;
    VkImageView depth_view = VK_NULL_HANDLE;
    VkExtent2D extent{};
    VkImage msaa_image = VK_NULL_HANDLE; // only when the renderer has more than one sample
    VkImageView msaa_view = VK_NULL_HANDLE;
};

class Renderer {
public:
    // `samples` above 1: targets carry a multisampled colour image and depth of that count.
    Renderer(const vk::Context& context, vk::PipelineCache& cache, VkFormat color_format,
             VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);
    ~Renderer(); // waits for the device
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    VkDescriptorSetLayout material_layout() const { return material_layout_.get(); }
    VkSampleCountFlagBits samples() const { return samples_; }

    // Prepares the draw list of a model and creates the pipelines its materials need for frames
    // with the features of `expected`. Other features (a light toggled, another debug view)
    // create theirs on first use, once each.
    void set_model(const scene::Model& model, const GpuModel& gpu_model, const scene::FrameFeatures& expected);

    // Replaces the lit pipelines' shaders and the shadow depth passes' (the viewer's hot reload:
    // phong.vert serves both). The pipelines in use are rebuilt at once; if that fails the old
    // shaders and pipelines stay and VulkanError is thrown.
    void reload_shaders(const ReloadedShaders& shaders);

    // Waits until frame slot `slot` is free, then begins its command buffer.
    VkCommandBuffer begin_frame(uint32_t slot) { return frames_.begin(slot); }
    // Writes the slot's uniform blocks (one memcpy each) and records the draws into the target.
    DrawStats record(VkCommandBuffer cmd, uint32_t slot, const Target& target, const scene::FrameState& frame,
                     bool light_cubes);
    // Ends and submits the slot's command buffer; semaphores are optional (the viewer's).
    void submit(uint32_t slot, VkSemaphore wait = VK_NULL_HANDLE, VkSemaphore signal = VK_NULL_HANDLE) {
        frames_.submit(slot, wait, signal);
    }
    // Computes the image-based light of PBR shading from an equirectangular radiance image
    // (EnvironmentMaps::load) and returns the milliseconds it took; waits for every frame slot.
    // Frames use it when their features say so (FrameFeatures::environment).
    double load_environment(uint32_t width, uint32_t height, std::span<const float> rgba) {
        frames_.wait_idle();
        return environment_.load(width, height, rgba);
    }
    // How many times the shadow maps were rendered (a still scene: once).
    uint64_t shadow_map_renders() const { return shadow_maps_.render_count(); }
    uint32_t shadow_map_layers() const { return shadow_maps_.map_layers(); }
    // CPU time the last record() spent blending morph targets (MorphBuffers::last_blend_ms).
    double morph_blend_ms() const { return morphs_ ? morphs_->last_blend_ms() : 0.0; }
    // Waits for every frame slot.
    void wait_idle() { frames_.wait_idle(); }

private:
    // Per frame in flight: one buffer holding the four blocks of set 0, and the set pointing at it.
    struct FrameUniforms {
        vk::Buffer buffer; // persistently mapped
        VkDescriptorSet set = VK_NULL_HANDLE;
    };
    void record_model(VkCommandBuffer cmd, const scene::FrameState& frame, DrawStats& stats);

    const vk::Context& context_;
    VkSampleCountFlagBits samples_;
    vk::OwnedDescriptorSetLayout frame_layout_;
    vk::OwnedDescriptorSetLayout material_layout_;
    ShadowSetLayouts shadow_layouts_;
    EnvironmentMaps environment_; // set 3, before the layout that names its set layout
    vk::OwnedPipelineLayout layout_;       // lit and light-cube pipelines
    vk::OwnedPipelineLayout depth_layout_; // the shadow maps' depth passes
    vk::OwnedDescriptorPool pool_;
    std::array<VkDeviceSize, 4> block_offsets_{};
    std::array<FrameUniforms, gpu::FRAMES_IN_FLIGHT> uniforms_;
    LitPipelines lit_pipelines_;
    LightCubes light_cubes_;
    ShadowMaps shadow_maps_;
    JointBuffer joints_; // set 0's skin bindings
    FrameRing frames_; // last: destroyed first, after waiting for the device

    const scene::Model* model_ = nullptr;
    const GpuModel* gpu_model_ = nullptr;
    std::optional<DrawList> draws_;
    std::optional<MorphBuffers> morphs_; // the blended vertices of morphed draws
    // The node world matrices and morph weights the draws (and so the shadow maps) were last
    // placed with: an animated model whose pose did not change (a paused viewer) keeps its maps.
    std::vector<glm::mat4> placed_pose_;
    std::vector<float> placed_weights_;
    std::vector<glm::mat4> rest_joints_; // the joint matrices of frames without a pose
};

} // namespace render
