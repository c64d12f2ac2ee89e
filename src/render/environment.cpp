#include "render/environment.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

#include "base/stopwatch.h"
#include "interface.h"
#include "render/image_upload.h"
#include "vk/check.h"
#include "vk/descriptors.h"

// SPIR-V compiled at build time from shaders_glsl/ (glslangValidator --vn).
#include "environment.comp.h"

namespace render {
namespace {

constexpr VkFormat MAP_FORMAT = VK_FORMAT_R16G16B16A16_SFLOAT; // storage-image capable on every device
constexpr VkFormat SOURCE_FORMAT = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr uint32_t IRRADIANCE_SOURCE_WIDTH = 64; // the irradiance pass sums every texel of this level

vk::Image make_map(const vk::Context& context, VkExtent2D extent, uint32_t levels, bool cube) {
    // Transfer: the neutral maps are cleared.
    return vk::Image(
        context, {extent, MAP_FORMAT,
                  VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                  VK_IMAGE_ASPECT_COLOR_BIT, levels, VK_SAMPLE_COUNT_1_BIT, cube ? 6u : 1u, false, cube});
}

// A 2D-array view of one level of `image`: what a storage write sees.
vk::OwnedImageView level_view(const vk::Context& context, const vk::Image& image, uint32_t level) {
    VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    info.image = image.handle();
    info.viewType = VK_IMAGE_VIEW_TYPE_2D_ARRAY;
    info.format = image.desc().format;
    info.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, level, 1, 0, image.desc().layers};
    VkImageView view = VK_NULL_HANDLE;
    VK_CHECK(vkCreateImageView(context.device(), &info, nullptr, &view));
    return {context.device(), view};
}

// The source's mip chain by 2x2 box filtering (an odd last row or column is averaged with
// itself), level 0 first, in one allocation.
std::vector<float> source_levels(uint32_t width, uint32_t height, std::span<const float> rgba,
                                 std::vector<VkExtent2D>& extents) {
    extents = {{width, height}};
    size_t total = size_t(width) * height * 4;
    while (extents.back().width > 1 || extents.back().height > 1) {
        const VkExtent2D in = extents.back();
        extents.push_back({std::max(in.width / 2, 1u), std::max(in.height / 2, 1u)});
        total += size_t(extents.back().width) * extents.back().height * 4;
    }
    std::vector<float> levels(total);
    std::copy(rgba.begin(), rgba.end(), levels.begin());
    size_t at = 0;
    for (size_t level = 1; level < extents.size(); ++level) {
        const VkExtent2D in = extents[level - 1], out = extents[level];
        const float* src = levels.data() + at;
        float* dst = levels.data() + at + size_t(in.width) * in.height * 4;
        for (uint32_t y = 0; y < out.height; ++y) {
            const float* row0 = src + size_t(std::min(2 * y, in.height - 1)) * in.width * 4;
            const float* row1 = src + size_t(std::min(2 * y + 1, in.height - 1)) * in.width * 4;
            for (uint32_t x = 0; x < out.width; ++x) {
                const size_t x0 = size_t(std::min(2 * x, in.width - 1)) * 4;
                const size_t x1 = size_t(std::min(2 * x + 1, in.width - 1)) * 4;
                for (size_t c = 0; c < 4; ++c) {
                    *dst++ = 0.25f * (row0[x0 + c] + row0[x1 + c] + row1[x0 + c] + row1[x1 + c]);
                }
            }
        }
        at += size_t(in.width) * in.height * 4;
    }
    return levels;
}

const VkImageLayout READ = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;

} // namespace

EnvironmentMaps::EnvironmentMaps(const vk::Context& context, vk::PipelineCache& cache)
    : context_(context), cache_(cache),
      layout_(
          vk::create_set_layout(context.device(),
                                {
                                    {gpu::BINDING_IRRADIANCE_MAP, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                     VK_SHADER_STAGE_FRAGMENT_BIT},
                                    {gpu::BINDING_PREFILTERED_MAP, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                     VK_SHADER_STAGE_FRAGMENT_BIT},
                                    {gpu::BINDING_BRDF_LUT, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                     VK_SHADER_STAGE_FRAGMENT_BIT},
                                })),
      pool_(
          vk::create_descriptor_pool(context.device(), 1, {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 3}})),
      set_(vk::allocate_set(context.device(), pool_.get(), layout_.get())) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = VK_FILTER_LINEAR;
    info.minFilter = VK_FILTER_LINEAR;
    info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
    info.addressModeU = info.addressModeV = info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    info.maxLod = VK_LOD_CLAMP_NONE;
    VkSampler sampler = VK_NULL_HANDLE;
    VK_CHECK(vkCreateSampler(context.device(), &info, nullptr, &sampler));
    sampler_ = {context.device(), sampler};

    // 1x1 black maps: what a PBR pipeline without an environment is never specialised to read,
    // but the set must point at something.
    irradiance_ = make_map(context, {1, 1}, 1, true);
    prefiltered_ = make_map(context, {1, 1}, 1, true);
    brdf_lut_ = make_map(context, {1, 1}, 1, false);
    context.submit_once([&](VkCommandBuffer cmd) {
        for (const vk::Image* image : {&irradiance_, &prefiltered_, &brdf_lut_}) {
            vk::transition(cmd, image->handle(), VK_IMAGE_ASPECT_COLOR_BIT,
                           {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                            VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                            VK_ACCESS_2_TRANSFER_WRITE_BIT});
            const VkClearColorValue black{};
            const VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, VK_REMAINING_MIP_LEVELS, 0,
                                              VK_REMAINING_ARRAY_LAYERS};
            vkCmdClearColorImage(cmd, image->handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &black, 1, &all);
            vk::transition(cmd, image->handle(), VK_IMAGE_ASPECT_COLOR_BIT,
                           {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, READ, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                            VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                            VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
        }
    });
    write_set();
}

void EnvironmentMaps::write_set() {
    vk::DescriptorWriter()
        .sampled_image(gpu::BINDING_IRRADIANCE_MAP, irradiance_.view(), sampler_.get())
        .sampled_image(gpu::BINDING_PREFILTERED_MAP, prefiltered_.view(), sampler_.get())
        .sampled_image(gpu::BINDING_BRDF_LUT, brdf_lut_.view(), sampler_.get())
        .write(context_.device(), set_);
}

double EnvironmentMaps::load(uint32_t width, uint32_t height, std::span<const float> rgba) {
    base::Stopwatch watch;
    const VkDevice device = context_.device();

    // The source with its mips, through one staging buffer.
    std::vector<VkExtent2D> extents;
    const std::vector<float> levels = source_levels(width, height, rgba, extents);
    const uint32_t level_count = uint32_t(extents.size());
    vk::Image source(context_, {{width, height},
                                SOURCE_FORMAT,
                                VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                VK_IMAGE_ASPECT_COLOR_BIT,
                                level_count});
    vk::Buffer staging = make_staging_buffer(context_, levels.size() * sizeof(float));
    std::memcpy(staging.mapped(), levels.data(), levels.size() * sizeof(float));
    uint32_t irradiance_level = 0;
    while (irradiance_level + 1 < level_count && extents[irradiance_level].width > IRRADIANCE_SOURCE_WIDTH)
        ++irradiance_level;

    irradiance_ = make_map(context_, {IRRADIANCE_SIZE, IRRADIANCE_SIZE}, 1, true);
    prefiltered_ = make_map(context_, {PREFILTERED_SIZE, PREFILTERED_SIZE}, PREFILTERED_LEVELS, true);
    brdf_lut_ = make_map(context_, {BRDF_LUT_SIZE, BRDF_LUT_SIZE}, 1, false);

    // One dispatch per target level, each with its own set: the source and that level's view.
    struct Dispatch {
        const vk::Image* image;
        uint32_t level;
        gpu::EnvironmentPush push;
    };
    std::vector<Dispatch> dispatches = {
        {&brdf_lut_, 0, {{float(gpu::ENV_PASS_BRDF_LUT), 0.0f, 0.0f, 0.0f}}},
        {&irradiance_, 0, {{float(gpu::ENV_PASS_IRRADIANCE), 0.0f, float(irradiance_level), 0.0f}}}};
    for (uint32_t level = 0; level < PREFILTERED_LEVELS; ++level) {
        const float size = float(PREFILTERED_SIZE >> level);
        const float texel = 4.0f * std::numbers::pi_v<float> / (6.0f * size * size);
        const float roughness = float(level) / float(PREFILTERED_LEVELS - 1);
        dispatches.push_back(
            {&prefiltered_, level, {{float(gpu::ENV_PASS_PREFILTER), roughness, 0.0f, texel}}});
    }

    vk::OwnedDescriptorSetLayout layout = vk::create_set_layout(
        device,
        {{gpu::BINDING_ENV_SOURCE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
         {gpu::BINDING_ENV_TARGET, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}});
    const uint32_t count = uint32_t(dispatches.size());
    vk::OwnedDescriptorPool pool = vk::create_descriptor_pool(
        device, count,
        {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, count}, {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, count}});
    const VkDescriptorSetLayout set_layout = layout.get();
    const vk::OwnedPipelineLayout pipeline_layout = vk::create_pipeline_layout(
        device, {set_layout}, {VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(gpu::EnvironmentPush)});
    vk::OwnedPipeline pipeline =
        vk::create_compute_pipeline(context_, cache_.handle(), pipeline_layout.get(), spv_environment_comp);

    std::vector<vk::OwnedImageView> views;
    std::vector<VkDescriptorSet> sets;
    vk::DescriptorWriter writer;
    for (const Dispatch& d : dispatches) {
        views.push_back(level_view(context_, *d.image, d.level));
        sets.push_back(vk::allocate_set(device, pool.get(), set_layout));
        writer.sampled_image(gpu::BINDING_ENV_SOURCE, source.view(), sampler_.get())
            .storage_image(gpu::BINDING_ENV_TARGET, views.back().get())
            .write(device, sets.back());
    }

    context_.submit_once([&](VkCommandBuffer cmd) {
        vk::transition(cmd, source.handle(), VK_IMAGE_ASPECT_COLOR_BIT,
                       {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                        VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COPY_BIT,
                        VK_ACCESS_2_TRANSFER_WRITE_BIT});
        std::vector<VkBufferImageCopy> copies;
        VkDeviceSize offset = 0;
        for (uint32_t level = 0; level < level_count; ++level) {
            VkBufferImageCopy copy{};
            copy.bufferOffset = offset;
            copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
            copy.imageExtent = {extents[level].width, extents[level].height, 1};
            copies.push_back(copy);
            offset += VkDeviceSize(extents[level].width) * extents[level].height * 4 * sizeof(float);
        }
        vkCmdCopyBufferToImage(cmd, staging.handle(), source.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                               uint32_t(copies.size()), copies.data());
        vk::transition(cmd, source.handle(), VK_IMAGE_ASPECT_COLOR_BIT,
                       {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, READ, VK_PIPELINE_STAGE_2_COPY_BIT,
                        VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                        VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
        for (const vk::Image* image : {&irradiance_, &prefiltered_, &brdf_lut_}) {
            vk::transition(cmd, image->handle(), VK_IMAGE_ASPECT_COLOR_BIT,
                           {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_NONE,
                            VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                            VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT});
        }
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.get());
        for (size_t i = 0; i < dispatches.size(); ++i) {
            const Dispatch& d = dispatches[i];
            const VkExtent2D extent = d.image->desc().extent;
            const uint32_t w = std::max(extent.width >> d.level, 1u),
                           h = std::max(extent.height >> d.level, 1u);
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_layout.get(), 0, 1,
                                    &sets[i], 0, nullptr);
            vkCmdPushConstants(cmd, pipeline_layout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(d.push),
                               &d.push);
            vkCmdDispatch(cmd, (w + 7) / 8, (h + 7) / 8, d.image->desc().layers);
        }
        for (const vk::Image* image : {&irradiance_, &prefiltered_, &brdf_lut_}) {
            vk::transition(cmd, image->handle(), VK_IMAGE_ASPECT_COLOR_BIT,
                           {VK_IMAGE_LAYOUT_GENERAL, READ, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                            VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                            VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
        }
    });
    write_set();
    return watch.ms();
}

} // namespace render
