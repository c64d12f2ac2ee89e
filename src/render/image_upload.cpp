#include "render/image_upload.h"

#include <algorithm>
#include <vector>

#include "base/cpu_time.h"
#include "base/heap.h"
#include "base/stopwatch.h"
#include "scene/import/mipmaps.h"

namespace render {
namespace {

// Adds the wall and process CPU time since its creation to two counters when it goes.
class SplitTimer {
public:
    SplitTimer(double* wall_ms, double* cpu_ms)
        : wall_ms_(wall_ms), cpu_ms_(cpu_ms),
          cpu_start_(wall_ms ? base::cpu_ms(CLOCK_PROCESS_CPUTIME_ID) : 0) {}
    ~SplitTimer() {
        if (!wall_ms_)
            return;
        *wall_ms_ += wall_.ms();
        *cpu_ms_ += base::cpu_ms(CLOCK_PROCESS_CPUTIME_ID) - cpu_start_;
    }
    SplitTimer(const SplitTimer&) = delete;
    SplitTimer& operator=(const SplitTimer&) = delete;

private:
    double* wall_ms_;
    double* cpu_ms_;
    base::Stopwatch wall_;
    double cpu_start_;
};

} // namespace

vk::Buffer make_staging_buffer(const vk::Context& context, VkDeviceSize size) {
    vk::Buffer staging(context, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                       VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    base::advise_huge_pages(staging.mapped(), size_t(size));
    return staging;
}

void upload_levels(const vk::Context& context, const vk::Buffer& staging, const vk::Image& target,
                   const LevelReader& read, UploadSplit* split) {
    const vk::ImageDesc& desc = target.desc();
    VkImage image = target.handle();
    auto* mapped = static_cast<uint8_t*>(staging.mapped());
    std::vector<VkBufferImageCopy> copies;
    VkDeviceSize used = 0;
    bool first = true;
    auto flush = [&](bool last) {
        SplitTimer timer(split ? &split->copy_ms : nullptr, split ? &split->copy_cpu_ms : nullptr);
        context.submit_once([&](VkCommandBuffer cmd) {
            // The first band starts the image's life as a copy destination; later ones wait for the
            // copies before them (write after write to the same image).
            vk::transition(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                           {first ? VK_IMAGE_LAYOUT_UNDEFINED : VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                            VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                            first ? VK_PIPELINE_STAGE_2_NONE : VK_PIPELINE_STAGE_2_COPY_BIT,
                            first ? VK_ACCESS_2_NONE : VK_ACCESS_2_TRANSFER_WRITE_BIT,
                            VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT});
            if (!copies.empty())
                vkCmdCopyBufferToImage(cmd, staging.handle(), image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                       uint32_t(copies.size()), copies.data());
            if (last)
                vk::transition(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                               {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                                VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                                VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
        });
        copies.clear();
        used = 0;
        first = false;
    };

    size_t stream_offset = 0;
    for (uint32_t level = 0; level < desc.mip_levels; ++level) {
        uint32_t width = scene::mip_size(desc.extent.width, level);
        uint32_t height = scene::mip_size(desc.extent.height, level);
        const VkDeviceSize row_bytes = VkDeviceSize(width) * 4;
        for (uint32_t row = 0; row < height;) {
            if (staging.size() - used < row_bytes)
                flush(false);
            uint32_t rows =
                uint32_t(std::min<VkDeviceSize>(height - row, (staging.size() - used) / row_bytes));
            VkDeviceSize bytes = rows * row_bytes;
            {
                SplitTimer timer(split ? &split->fill_ms : nullptr, split ? &split->fill_cpu_ms : nullptr);
                read(mapped + used, stream_offset, size_t(bytes));
            }
            VkBufferImageCopy copy{};
            copy.bufferOffset = used;
            copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
            copy.imageOffset = {0, int32_t(row), 0};
            copy.imageExtent = {width, rows, 1};
            copies.push_back(copy);
            used += bytes;
            stream_offset += size_t(bytes);
            row += rows;
        }
    }
    flush(true);
}

} // namespace render
