// render::EnvironmentMaps: the image-based light of PBR shading (set 3, docs/lighting.md,
// "Image-based light"): an irradiance cube, a GGX-prefiltered radiance cube and the split-sum
// BRDF table, computed on the device from an equirectangular radiance image.
#pragma once
#include <cstdint>
#include <span>

#include "vk/context.h"
#include "vk/owned.h"
#include "vk/pipeline.h"
#include "vk/resources.h"

namespace render {

class EnvironmentMaps {
public:
    static constexpr uint32_t IRRADIANCE_SIZE = 16;   // texels per cube face: irradiance is smooth
    static constexpr uint32_t PREFILTERED_SIZE = 128; // level 0, roughness 0
    static constexpr uint32_t PREFILTERED_LEVELS = 6; // 128 to 4 texels: roughness 0, 0.2, ... 1
    static constexpr uint32_t BRDF_LUT_SIZE = 64;

    // Neutral maps (black, no light) until load().
    EnvironmentMaps(const vk::Context& context, vk::PipelineCache& cache);
    EnvironmentMaps(const EnvironmentMaps&) = delete;
    EnvironmentMaps& operator=(const EnvironmentMaps&) = delete;

    VkDescriptorSetLayout layout() const { return layout_.get(); }
    VkDescriptorSet set() const { return set_; }

    // Computes the maps from `width` x `height` linear RGBA floats, the top row first (the
    // equirectangular mapping of environment.comp), and waits for the device. No frame that
    // reads the set may be in flight. Returns the milliseconds it took.
    double load(uint32_t width, uint32_t height, std::span<const float> rgba);

private:
    void write_set();

    const vk::Context& context_;
    vk::PipelineCache& cache_;
    vk::OwnedDescriptorSetLayout layout_;
    vk::OwnedDescriptorPool pool_;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
    vk::OwnedSampler sampler_;
    vk::Image irradiance_;
    vk::Image prefiltered_;
    vk::Image brdf_lut_;
};

} // namespace render
