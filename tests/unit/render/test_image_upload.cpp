// render::upload_levels on the machine's driver: every texel of every mip level arrives, whatever
// the staging buffer's size.
#include <atomic>
#include <vector>

#include <gtest/gtest.h>

#include "render/image_upload.h"
#include "scene/import/mipmaps.h"
#include "vk/check.h"

namespace {

// A byte for each position of the level stream that no shifted or swapped band reproduces.
uint8_t stream_byte(size_t offset) {
    return uint8_t((offset * 2654435761u) >> 13);
}

struct Level {
    size_t offset, bytes;
};

// Uploads a width x height image with a full mip chain through `staging_bytes` of staging, reads
// every level back and compares it with the stream; returns the levels' place in the stream.
std::vector<Level> upload_and_compare(uint32_t width, uint32_t height, VkDeviceSize staging_bytes) {
    std::atomic<uint32_t> messages{0};
    std::vector<Level> levels;
    {
        vk::ContextOptions options;
        options.validation = true;
        options.validation_messages = &messages;
        vk::Context context(options);
        VkExtent2D extent{width, height};
        vk::Image image(context, {extent, VK_FORMAT_R8G8B8A8_UNORM,
                                  VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                      VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                  VK_IMAGE_ASPECT_COLOR_BIT, vk::full_mip_count(extent)});
        size_t total = 0;
        for (uint32_t level = 0; level < image.desc().mip_levels; ++level) {
            size_t bytes = size_t(scene::mip_size(width, level)) * scene::mip_size(height, level) * 4;
            levels.push_back({total, bytes});
            total += bytes;
        }
        vk::Buffer staging(context, staging_bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                           VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
        render::upload_levels(context, staging, image, [&](uint8_t* out, size_t offset, size_t bytes) {
            bool in_one_level = false;
            for (const Level& l : levels)
                in_one_level |= offset >= l.offset && offset + bytes <= l.offset + l.bytes;
            EXPECT_TRUE(in_one_level) << "read of " << bytes << " bytes at " << offset;
            for (size_t i = 0; i < bytes; ++i)
                out[i] = stream_byte(offset + i);
        });

        vk::Buffer readback(context, total, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                            VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
        context.submit_once([&](VkCommandBuffer cmd) {
            vk::transition(cmd, image.handle(), VK_IMAGE_ASPECT_COLOR_BIT,
                           {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                            VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE,
                            VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
            std::vector<VkBufferImageCopy> copies;
            for (uint32_t level = 0; level < levels.size(); ++level) {
                VkBufferImageCopy copy{};
                copy.bufferOffset = levels[level].offset;
                copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
                copy.imageExtent = {scene::mip_size(width, level), scene::mip_size(height, level), 1};
                copies.push_back(copy);
            }
            vkCmdCopyImageToBuffer(cmd, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                   readback.handle(), uint32_t(copies.size()), copies.data());
        });
        const auto* bytes = static_cast<const uint8_t*>(readback.mapped());
        size_t wrong = 0, first_wrong = total;
        for (size_t i = 0; i < total; ++i) {
            if (bytes[i] != stream_byte(i)) {
                ++wrong;
                first_wrong = std::min(first_wrong, i);
            }
        }
        EXPECT_EQ(wrong, 0u) << "first wrong byte at " << first_wrong << " of " << total;
    }
    EXPECT_EQ(messages.load(), 0u) << "validation messages";
    return levels;
}

// 300 x 200 with a 3000-byte staging buffer: two rows of level 0 per band, so bands end inside
// levels and the small levels share bands.
TEST(ImageUpload, SmallStagingBuffer) {
    EXPECT_EQ(upload_and_compare(300, 200, 3000).size(), 9u);
}

// One band for the whole chain.
TEST(ImageUpload, StagingLargerThanTheImage) {
    upload_and_compare(37, 5, 1 << 20);
}

// Exactly one row of level 0 fits.
TEST(ImageUpload, StagingOfOneRow) {
    upload_and_compare(64, 3, 64 * 4);
}

} // namespace
