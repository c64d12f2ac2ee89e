// render::ShadowMaps: the shadow maps of the directional and the spot light (one depth array
// image, a layer each), the point lights' cube maps of distance (one cube array image, a cube per
// casting light, each face a depth pass of its own), the depth passes that fill them, and set 2,
// through which the lit pass reads them. The depth passes draw with phong.vert itself (SPEC_SHADOW_PASS), so whatever moves a
// vertex in the lit pass moves it in the maps too. Maps are re-rendered only when their views,
// the lights that cast or the casters changed, each map on its own (the directional one stays
// while an orbiting camera moves the flashlight; a point light's cube while it stands still); a
// still scene renders them once.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <vector>

#include "interface.h"
#include "render/draw_list.h"
#include "render/gpu_model.h"
#include "render/reloaded_shaders.h"
#include "scene/eval/frame_state.h"
#include "scene/model.h"
#include "vk/context.h"
#include "vk/owned.h"
#include "vk/pipeline.h"
#include "vk/resources.h"

namespace render {

// Set 2's two layouts: the lit pipelines' (the shadow block and the maps) and the depth passes'
// (the block alone: the maps are their attachments).
struct ShadowSetLayouts {
    vk::OwnedDescriptorSetLayout lit;
    vk::OwnedDescriptorSetLayout depth;
};
ShadowSetLayouts create_shadow_set_layouts(VkDevice device);

class ShadowMaps {
public:
    // `depth_layout`: sets frame, material and layouts.depth, with the lit pipelines' push constants.
    ShadowMaps(const vk::Context& context, vk::PipelineCache& cache, const ShadowSetLayouts& layouts,
               VkPipelineLayout depth_layout);

    // The casters changed (another model, moved nodes): the next frame re-renders the maps.
    void invalidate() {
        rendered_ = {};
        rendered_points_ = {};
    }

    // Rebuilds every existing depth pipeline from new SPIR-V (the viewer's hot reload). On failure
    // nothing changes and VulkanError propagates; on success `wait_unused` is called before the old
    // pipelines are destroyed.
    void reload(const ReloadedShaders& shaders, const std::function<void()>& wait_unused);

    // Writes slot `slot`'s shadow block and, when something changed, records the depth passes of
    // the maps `state` needs, leaving the image ready for the lit pass's fragment shaders.
    // `wait_idle` is called before a map of another size replaces the current one.
    // `frame_set` is the slot's set 0, which phong.vert declares in the depth pass too.
    void record(VkCommandBuffer cmd, uint32_t slot, VkDescriptorSet frame_set, const scene::FrameState& state,
                const scene::Model& model, const GpuModel& gpu_model, const DrawList& draws,
                const std::function<void()>& wait_idle);

    // The lit pass's set 2 for frame slot `slot`.
    VkDescriptorSet lit_set(uint32_t slot) const { return slots_[slot].lit_set; }

    // How many times a map was rendered (tests and bench: a still scene renders each once).
    uint64_t render_count() const { return render_count_; }
    // Layers of the directional and spot maps' image: 2 only while the spot casts (tests).
    uint32_t map_layers() const { return maps_.image.desc().layers; }

private:
    struct Slot {
        vk::Buffer block; // gpu::ShadowBlock, persistently mapped
        VkDescriptorSet lit_set = VK_NULL_HANDLE;
        VkDescriptorSet depth_set = VK_NULL_HANDLE;
    };
    // What a map was last rendered from; equal inputs give an equal map.
    struct Rendered {
        gpu::ShadowView view{};
        bool casts = false; // false: cleared, nothing drawn (its light is off or casts none)
        float slope_bias = 0;
        bool operator==(const Rendered& other) const;
    };
    // The depth pipeline of a caster's material: masked ones sample the diffuse alpha; a point
    // light's faces write the distance (shadow_distance.frag).
    struct DepthKey {
        bool mask = false;
        uint32_t material = 0; // gpu::MATERIAL_* bits, for masked materials only
        bool distance = false;
        uint32_t skin_influences = 0; // SPEC_SKIN_INFLUENCES: skinned casters follow their joints
        auto operator<=>(const DepthKey&) const = default;
    };
    // A depth image with an attachment view per layer; the image's own view is what set 2 samples.
    struct Layers {
        vk::Image image;
        std::vector<vk::OwnedImageView> attachments;
        bool readable = false; // out of UNDEFINED: in SHADER_READ_ONLY_OPTIMAL between frames
    };
    // One depth pass into layers [first, first + count) of `target`, a layer each, drawing with
    // gl_InstanceIndex first_instance + i, and nothing but the clear unless `casts`.
    struct Pass {
        Layers* target;
        uint32_t first;
        uint32_t count;
        uint32_t first_instance;
        bool casts;
        bool distance;
        float slope_bias;
        glm::vec3 light{}; // distance passes: the point light, whose faces skip the draws outside them
    };
    Layers create_layers(uint32_t size, uint32_t layers, bool cube) const;
    void write_lit_sets();
    VkPipeline depth_pipeline(const GpuMaterial& material, bool distance, uint32_t skin_influences);
    vk::OwnedPipeline create_pipeline(const DepthKey& key) const;
    // The cubes of the casting point lights that moved (all of them after a resize).
    void record_cubes(VkCommandBuffer cmd, uint32_t slot, VkDescriptorSet frame_set, const scene::FrameState& state,
                      const scene::Model& model, const GpuModel& gpu_model, const DrawList& draws,
                      const std::function<void()>& wait_idle);
    void render(VkCommandBuffer cmd, uint32_t slot, VkDescriptorSet frame_set, const Pass& pass,
                const scene::Model& model, const GpuModel& gpu_model, const DrawList& draws);
    void record_casters(VkCommandBuffer cmd, uint32_t slot, VkDescriptorSet frame_set, const Pass& pass,
                        uint32_t instance, const scene::Model& model, const GpuModel& gpu_model,
                        const DrawList& draws);

    const vk::Context& context_;
    vk::PipelineCache& cache_;
    VkPipelineLayout depth_layout_;
    vk::OwnedDescriptorPool pool_;
    std::array<Slot, gpu::FRAMES_IN_FLIGHT> slots_;
    vk::OwnedSampler sampler_; // depth comparison, bilinear, border: lit
    Layers maps_;  // one layer per gpu::SHADOW_VIEW_*
    Layers cubes_; // gpu::CUBE_FACES layers per casting point light
    std::array<std::optional<Rendered>, gpu::SHADOW_VIEWS> rendered_; // per layer
    // Per point light: the position and 1 / far distance its cube was rendered from.
    std::array<std::optional<glm::vec4>, gpu::MAX_POINT_LIGHTS> rendered_points_;
    std::map<DepthKey, vk::OwnedPipeline> pipelines_;
    ReloadedShaders shaders_; // empty: the shaders embedded at build time
    uint64_t render_count_ = 0;
};

} // namespace render
