#include "render/gpu_model.h"

#include <algorithm>
#include <cstring>
#include <set>
#include <span>

#include "base/stopwatch.h"
#include "interface.h"
#include "render/image_upload.h"
#include "scene/import/mipmaps.h"
#include "vk/check.h"
#include "vk/descriptors.h"

namespace render {
namespace {

VkFilter to_vk(scene::Filter filter) {
    return filter == scene::Filter::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
}

VkSamplerAddressMode to_vk(scene::Wrap wrap) {
    switch (wrap) {
    case scene::Wrap::ClampToEdge:
        return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    case scene::Wrap::MirroredRepeat:
        return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
    default:
        return VK_SAMPLER_ADDRESS_MODE_REPEAT;
    }
}

bool same_sampler(const scene::Sampler& a, const scene::Sampler& b) {
    return a.mag_filter == b.mag_filter && a.min_filter == b.min_filter && a.mip_filter == b.mip_filter &&
           a.use_mipmaps == b.use_mipmaps && a.wrap_s == b.wrap_s && a.wrap_t == b.wrap_t;
}

VkDeviceSize align_up(VkDeviceSize value, VkDeviceSize alignment) {
    return (value + alignment - 1) / alignment * alignment;
}

// The staging buffer images go through: large images are copied in bands of rows, so its size,
// not the largest image's, is what the upload adds to peak memory.
constexpr VkDeviceSize STAGING_BYTES = 4u << 20;

gpu::vec4 row(const glm::vec3& r) {
    return {r.x, r.y, r.z, 0.0f};
}

// A metallic-roughness material whose normal map and metallic-roughness map are sampled alike (same
// size, uv set, transform and sampler) gets them packed into one image: rg = the
// normal's xy (z is rebuilt in the shader), b = roughness, a = metallic. One sample per pixel less,
// and one image in memory less.
bool packs_normal_with_metallic_roughness(const scene::Model& model, const scene::Material& material) {
    const scene::TextureRef& normal = material.normal;
    const scene::TextureRef& mr = material.specular;
    if (material.workflow != scene::SpecularWorkflow::MetallicRoughness || !normal.valid() || !mr.valid() ||
        normal.texcoord != mr.texcoord || normal.transform_row0 != mr.transform_row0 ||
        normal.transform_row1 != mr.transform_row1)
        return false;
    const scene::Texture& normal_texture = model.textures[static_cast<size_t>(normal.texture)];
    const scene::Texture& mr_texture = model.textures[static_cast<size_t>(mr.texture)];
    const scene::Image& a = model.images[normal_texture.image];
    const scene::Image& b = model.images[mr_texture.image];
    // Equal sizes make equal mip chains (scene/import/mipmaps.h); the sizes outlive the pixels, so the
    // answer is the same before and after the upload.
    return same_sampler(normal_texture.sampler, mr_texture.sampler) && a.width == b.width &&
           a.height == b.height;
}

// Interleaves `texels` RGBA8 texels of a normal map and a metallic-roughness map as
// packs_normal_with_metallic_roughness describes.
void pack_normal_with_metallic_roughness(uint8_t* out, const uint8_t* normal, const uint8_t* mr,
                                         size_t texels) {
    for (size_t i = 0; i < texels; ++i) {
        out[4 * i + 0] = normal[4 * i + 0];
        out[4 * i + 1] = normal[4 * i + 1];
        out[4 * i + 2] = mr[4 * i + 1];
        out[4 * i + 3] = mr[4 * i + 2];
    }
}

} // namespace

GpuModel::GpuModel(const vk::Context& context, scene::Model& model, VkDescriptorSetLayout material_layout,
                   std::optional<float> shininess_override, UploadTimings* timings)
    : context_(context) {
    base::Stopwatch watch;
    upload_geometry(model);
    upload_images(model, timings ? &timings->images : nullptr);
    create_material_sets(model, material_layout, shininess_override);
    if (timings)
        timings->upload_ms = watch.ms();
}

void GpuModel::upload_geometry(const scene::Model& model) {
    const VkBufferUsageFlags dst = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    VkDeviceSize vertex_bytes = model.vertices.size() * sizeof(scene::Vertex);
    VkDeviceSize index_bytes = model.indices.size() * sizeof(uint32_t);
    vertices_ = vk::Buffer(context_, std::max<VkDeviceSize>(vertex_bytes, 4),
                           VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | dst, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    indices_ = vk::Buffer(context_, std::max<VkDeviceSize>(index_bytes, 4),
                          VK_BUFFER_USAGE_INDEX_BUFFER_BIT | dst, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    vk::Buffer staging = make_staging_buffer(context_, std::max<VkDeviceSize>(vertex_bytes + index_bytes, 4));
    auto* mapped = static_cast<uint8_t*>(staging.mapped());
    if (vertex_bytes)
        std::memcpy(mapped, model.vertices.data(), vertex_bytes);
    if (index_bytes)
        std::memcpy(mapped + vertex_bytes, model.indices.data(), index_bytes);
    context_.submit_once([&](VkCommandBuffer cmd) {
        VkBufferCopy vertex_copy{0, 0, vertex_bytes};
        if (vertex_bytes)
            vkCmdCopyBuffer(cmd, staging.handle(), vertices_.handle(), 1, &vertex_copy);
        VkBufferCopy index_copy{vertex_bytes, 0, index_bytes};
        if (index_bytes)
            vkCmdCopyBuffer(cmd, staging.handle(), indices_.handle(), 1, &index_copy);
        // Vertex and index reads of later frames wait for these copies.
        VkMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
        barrier.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
        barrier.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
        barrier.dstStageMask = VK_PIPELINE_STAGE_2_VERTEX_INPUT_BIT;
        barrier.dstAccessMask = VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_INDEX_READ_BIT;
        VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        dependency.memoryBarrierCount = 1;
        dependency.pMemoryBarriers = &barrier;
        vkCmdPipelineBarrier2(cmd, &dependency);
    });
}

std::array<GpuModel::MaterialSlot, gpu::TEXTURE_SLOTS> GpuModel::slots_of(const scene::Material& material) {
    bool specular_srgb = material.workflow != scene::SpecularWorkflow::MetallicRoughness;
    return {{{material.diffuse, gpu::SLOT_DIFFUSE, gpu::BINDING_DIFFUSE_MAP, true},
             {material.specular, gpu::SLOT_SPECULAR, gpu::BINDING_SPECULAR_MAP, specular_srgb},
             {material.normal, gpu::SLOT_NORMAL, gpu::BINDING_NORMAL_MAP, false},
             {material.emissive, gpu::SLOT_EMISSIVE, gpu::BINDING_EMISSIVE_MAP, true},
             {material.occlusion, gpu::SLOT_OCCLUSION, gpu::BINDING_OCCLUSION_MAP, false},
             {material.metallic_roughness, gpu::SLOT_METALLIC_ROUGHNESS, gpu::BINDING_METALLIC_ROUGHNESS_MAP, false},
             {material.specular_strength, gpu::SLOT_SPECULAR_STRENGTH, gpu::BINDING_SPECULAR_STRENGTH_MAP, false}}};
}

GpuModel::ImageKey GpuModel::image_key(const scene::Model& model, const scene::Material& material,
                                       const MaterialSlot& slot) {
    auto image_of = [&](const scene::TextureRef& ref) { return model.textures[size_t(ref.texture)].image; };
    if (packs_normal_with_metallic_roughness(model, material) &&
        (slot.slot == gpu::SLOT_NORMAL || slot.slot == gpu::SLOT_SPECULAR))
        return {image_of(material.normal), image_of(material.specular), false};
    return {image_of(slot.ref), ImageKey::SINGLE, slot.srgb};
}

void GpuModel::upload_images(scene::Model& model, UploadSplit* split) {
    // What the materials sample; each image's CPU pixels go once its last upload is done, so that
    // the CPU and GPU copies of all images never coexist.
    std::set<ImageKey> uploads;
    for (const scene::Material& material : model.materials) {
        for (const MaterialSlot& slot : slots_of(material)) {
            if (slot.ref.valid())
                uploads.insert(image_key(model, material, slot));
        }
    }
    std::vector<uint32_t> pending(model.images.size(), 0);
    VkDeviceSize largest_row = 4;
    for (const ImageKey& key : uploads) {
        ++pending[key.image];
        if (key.packed_with != ImageKey::SINGLE)
            ++pending[key.packed_with];
        largest_row = std::max<VkDeviceSize>(largest_row, VkDeviceSize(model.images[key.image].width) * 4);
    }
    vk::Buffer staging = make_staging_buffer(context_, std::max(STAGING_BYTES, largest_row));
    const VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    // A reader of the stream upload_levels asks for: level 0 from `level0`, the rest from `mips`.
    auto stream = [](const base::PixelBytes& level0, const base::PixelBytes& mips) {
        return [&level0, &mips](size_t offset) {
            return offset < level0.size() ? level0.data() + offset : mips.data() + (offset - level0.size());
        };
    };
    static const std::vector<uint8_t> white_texel = {255, 255, 255, 255},
                                      flat_normal_texel = {128, 128, 255, 255};
    for (auto [image, texel] :
         {std::pair(&white_, &white_texel), std::pair(&flat_normal_, &flat_normal_texel)}) {
        *image = vk::Image(context_, {{1, 1}, VK_FORMAT_R8G8B8A8_UNORM, usage, VK_IMAGE_ASPECT_COLOR_BIT, 1});
        upload_levels(context_, staging, *image, [texel = texel](uint8_t* out, size_t, size_t bytes) {
            std::memcpy(out, texel->data(), bytes);
        });
    }

    for (const ImageKey& key : uploads) {
        scene::Image& source = model.images[key.image];
        const base::PixelBytes& mips = key.srgb ? source.srgb_mips : source.linear_mips;
        VkExtent2D extent{source.width, source.height};
        vk::ImageDesc desc{extent, key.srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM, usage,
                           VK_IMAGE_ASPECT_COLOR_BIT, mips.empty() ? 1 : vk::full_mip_count(extent)};
        auto [it, inserted] = images_.emplace(key, vk::Image(context_, desc));
        auto at = stream(source.rgba, mips);
        if (key.packed_with == ImageKey::SINGLE) {
            upload_levels(
                context_, staging, it->second,
                [&](uint8_t* out, size_t offset, size_t bytes) { std::memcpy(out, at(offset), bytes); }, split);
        } else {
            const scene::Image& mr = model.images[key.packed_with];
            auto mr_at = stream(mr.rgba, mr.linear_mips);
            upload_levels(
                context_, staging, it->second,
                [&](uint8_t* out, size_t offset, size_t bytes) {
                    pack_normal_with_metallic_roughness(out, at(offset), mr_at(offset), bytes / 4);
                },
                split);
        }

        for (uint32_t index : {key.image, key.packed_with}) {
            if (index == ImageKey::SINGLE || --pending[index] > 0)
                continue;
            // The GPU has every copy it needs: the CPU one is not needed again.
            scene::Image& done = model.images[index];
            base::PixelBytes().swap(done.rgba);
            base::PixelBytes().swap(done.srgb_mips);
            base::PixelBytes().swap(done.linear_mips);
        }
    }
}

VkSampler GpuModel::sampler_for(const scene::Sampler& desc) {
    for (auto& [known, sampler] : samplers_) {
        if (same_sampler(known, desc))
            return sampler.get();
    }
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = to_vk(desc.mag_filter);
    info.minFilter = to_vk(desc.min_filter);
    info.mipmapMode = desc.mip_filter == scene::Filter::Nearest ? VK_SAMPLER_MIPMAP_MODE_NEAREST
                                                                : VK_SAMPLER_MIPMAP_MODE_LINEAR;
    info.addressModeU = to_vk(desc.wrap_s);
    info.addressModeV = to_vk(desc.wrap_t);
    info.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    info.maxLod = desc.use_mipmaps ? VK_LOD_CLAMP_NONE : 0.0f;
    VkSampler sampler = VK_NULL_HANDLE;
    VK_CHECK(vkCreateSampler(context_.device(), &info, nullptr, &sampler));
    samplers_.emplace_back(desc, vk::OwnedSampler(context_.device(), sampler));
    return sampler;
}

void GpuModel::create_material_sets(const scene::Model& model, VkDescriptorSetLayout layout,
                                    std::optional<float> shininess_override) {
    uint32_t count = static_cast<uint32_t>(std::max<size_t>(model.materials.size(), 1));
    VkDeviceSize stride =
        align_up(sizeof(gpu::MaterialBlock), context_.properties.limits.minUniformBufferOffsetAlignment);
    material_stride_ = stride;
    material_blocks_ = vk::Buffer(context_, stride * count, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                  VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);

    pool_ = vk::create_descriptor_pool(context_.device(), count,
                                       {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, count},
                                        {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, count * gpu::TEXTURE_SLOTS}});

    scene::Material fallback;
    vk::DescriptorWriter writer;
    for (uint32_t m = 0; m < count; ++m) {
        const scene::Material& material = m < model.materials.size() ? model.materials[m] : fallback;
        gpu::MaterialBlock block{};
        block.diffuse_factor = material.diffuse_factor;
        block.specular_factor = {material.specular_factor, material.specular_weight};
        block.emissive_factor = {material.emissive_factor, 0.0f};
        block.glossiness_factor = material.glossiness_factor;
        block.normal_scale = material.normal_scale;
        block.alpha_cutoff = material.alpha_cutoff;
        block.metallic_factor = material.metallic_factor;
        block.roughness_factor = material.roughness_factor;
        block.shininess_override = shininess_override.value_or(0.0f);
        block.shininess = material.shininess;
        block.occlusion_strength = material.occlusion_strength;
        const float reflectance = (material.ior - 1.0f) / (material.ior + 1.0f);
        block.specular_color = {material.specular_color, reflectance * reflectance};
        uint32_t features =
            (material.workflow == scene::SpecularWorkflow::MetallicRoughness
                 ? gpu::MATERIAL_METALLIC_ROUGHNESS
                 : 0u) |
            (material.gloss_in_specular_alpha ? gpu::MATERIAL_GLOSS_IN_SPECULAR_ALPHA : 0u) |
            (material.workflow == scene::SpecularWorkflow::Phong ? gpu::MATERIAL_EXPLICIT_SHININESS : 0u) |
            (material.workflow == scene::SpecularWorkflow::SpecularExtension ||
                     material.workflow == scene::SpecularWorkflow::Phong
                 ? gpu::MATERIAL_SPECULAR_COLOR
                 : 0u) |
            (material.occlusion.valid() ? gpu::MATERIAL_OCCLUSION_MAP : 0u) |
            (material.double_sided ? gpu::MATERIAL_DOUBLE_SIDED : 0u) |
            (material.normal.valid() ? 0u : gpu::MATERIAL_NO_NORMAL_MAP) |
            (material.emissive.valid() ? gpu::MATERIAL_EMISSIVE_MAP : 0u) |
            (packs_normal_with_metallic_roughness(model, material) ? gpu::MATERIAL_NORMAL_IN_SPECULAR_MAP
                                                                   : 0u);

        VkDescriptorSet set = vk::allocate_set(context_.device(), pool_.get(), layout);
        writer.uniform_buffer(gpu::BINDING_MATERIAL, material_blocks_.handle(), stride * m,
                              sizeof(gpu::MaterialBlock));
        for (const MaterialSlot& slot : slots_of(material)) {
            block.uv_transform[slot.slot * 2] = row(slot.ref.transform_row0);
            block.uv_transform[slot.slot * 2 + 1] = row(slot.ref.transform_row1);
            features |= (slot.ref.texcoord & 1u) << (gpu::MATERIAL_UV1_SHIFT + slot.slot);
            if (slot.ref.transform_row0 != glm::vec3(1, 0, 0) ||
                slot.ref.transform_row1 != glm::vec3(0, 1, 0))
                features |= gpu::MATERIAL_UV_TRANSFORM;
            VkImageView view = (slot.slot == gpu::SLOT_NORMAL ? flat_normal_ : white_).view();
            VkSampler sampler = sampler_for(scene::Sampler{});
            if (slot.ref.valid()) {
                view = images_.at(image_key(model, material, slot)).view();
                sampler = sampler_for(model.textures[static_cast<size_t>(slot.ref.texture)].sampler);
            }
            writer.sampled_image(slot.binding, view, sampler);
        }
        writer.write(context_.device(), set);
        std::memcpy(static_cast<uint8_t*>(material_blocks_.mapped()) + stride * m, &block, sizeof(block));
        materials_.push_back({set, material.alpha_mode, features});
    }
}

void GpuModel::set_shininess_override(std::optional<float> shininess_override) {
    auto* blocks = static_cast<uint8_t*>(material_blocks_.mapped());
    for (size_t m = 0; m < materials_.size(); ++m) {
        auto* block = reinterpret_cast<gpu::MaterialBlock*>(blocks + material_stride_ * m);
        block->shininess_override = shininess_override.value_or(0.0f);
    }
}

} // namespace render
