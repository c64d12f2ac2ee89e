// render::GpuModel: a scene::Model's GPU resources: vertex and index buffers, textures with full
// mip chains, samplers, and one descriptor set (set 1) per material.
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "interface.h"
#include "render/image_upload.h"
#include "scene/model.h"
#include "vk/context.h"
#include "vk/owned.h"
#include "vk/resources.h"

namespace render {

struct GpuMaterial {
    VkDescriptorSet set = VK_NULL_HANDLE;
    scene::AlphaMode alpha_mode = scene::AlphaMode::Opaque;
    uint32_t features = 0; // gpu::MATERIAL_* bits: the lit pipeline's SPEC_MATERIAL
    bool double_sided() const { return (features & gpu::MATERIAL_DOUBLE_SIDED) != 0; }
};

struct UploadTimings {
    double upload_ms = 0; // staging copies and mip generation, until the GPU has finished
    UploadSplit images;   // the images' part of it
};

class GpuModel {
public:
    // `material_layout` is the renderer's set-1 layout. `shininess_override` > 0 replaces every
    // material's shininess (the scene file's material.shininess). Each image's CPU pixels are
    // released once uploaded (Model::images keep their sizes and flags).
    GpuModel(const vk::Context& context, scene::Model& model, VkDescriptorSetLayout material_layout,
             std::optional<float> shininess_override, UploadTimings* timings = nullptr);
    GpuModel(const GpuModel&) = delete;
    GpuModel& operator=(const GpuModel&) = delete;

    const vk::Buffer& vertices() const { return vertices_; }
    const vk::Buffer& indices() const { return indices_; }
    const std::vector<GpuMaterial>& materials() const { return materials_; }
    // Replaces the shininess override of every material (the viewer's panel). No frame that uses
    // the materials may be in flight.
    void set_shininess_override(std::optional<float> shininess_override);

private:
    // One uploaded image: model image `image` in one colour space, or packed with image
    // `packed_with` (a normal map with a metallic-roughness map).
    struct ImageKey {
        static constexpr uint32_t SINGLE = UINT32_MAX;
        uint32_t image = 0;
        uint32_t packed_with = SINGLE;
        bool srgb = false;
        auto operator<=>(const ImageKey&) const = default;
    };
    // A material's texture slot: which texture, its shader slot and binding, and its colour space.
    struct MaterialSlot {
        const scene::TextureRef& ref;
        uint32_t slot;
        uint32_t binding;
        bool srgb;
    };
    static std::array<MaterialSlot, gpu::TEXTURE_SLOTS> slots_of(const scene::Material& material);
    // The image a valid slot samples.
    static ImageKey image_key(const scene::Model& model, const scene::Material& material,
                              const MaterialSlot& slot);
    VkSampler sampler_for(const scene::Sampler& sampler);
    void upload_geometry(const scene::Model& model);
    void upload_images(scene::Model& model, UploadSplit* split);
    void create_material_sets(const scene::Model& model, VkDescriptorSetLayout layout,
                              std::optional<float> shininess_override);

    const vk::Context& context_;
    vk::Buffer vertices_;
    vk::Buffer indices_;
    vk::Buffer material_blocks_;
    VkDeviceSize material_stride_ = 0; // one gpu::MaterialBlock per material, at this stride
    std::map<ImageKey, vk::Image> images_;
    vk::Image white_;       // neutral diffuse / specular / emissive (1x1, value 1)
    vk::Image flat_normal_; // neutral normal map (0.5, 0.5, 1)
    std::vector<std::pair<scene::Sampler, vk::OwnedSampler>> samplers_;
    vk::OwnedDescriptorPool pool_;
    std::vector<GpuMaterial> materials_;
};

} // namespace render
