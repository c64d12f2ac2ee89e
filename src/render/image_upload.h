// render::upload_levels: an RGBA8 image and its mip chain copied to the device through a staging
// buffer that may be much smaller than the image.
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>

#include "vk/context.h"
#include "vk/resources.h"

namespace render {

// A host-visible, coherent buffer of `size` bytes for copies to the device, its mapping advised for
// huge pages before the caller's first write (base/heap.h).
vk::Buffer make_staging_buffer(const vk::Context& context, VkDeviceSize size);

// Writes `bytes` bytes of an image's level stream, from byte `offset`, to `out`.
using LevelReader = std::function<void(uint8_t* out, size_t offset, size_t bytes)>;

// Where uploads' time goes, summed over calls (wall ms and the process's CPU ms): the reader
// filling the staging buffer on this thread, and the buffer-to-image copies with their submit and
// wait (lavapipe copies on its queue thread, linear rows into its tiled layout, while this one waits).
struct UploadSplit {
    double fill_ms = 0;
    double fill_cpu_ms = 0;
    double copy_ms = 0;
    double copy_cpu_ms = 0;
};

// Uploads every mip level of `target`, read as one stream of tightly packed RGBA8 rows (level 0,
// then the chain of scene/import/mipmaps.h), and leaves the whole image in SHADER_READ_ONLY_OPTIMAL.
// Rows go in bands that fill `staging` (at least one row of level 0 must fit), each band's copy
// waited for before the next refills it; no reader call spans two levels.
// With `split`, adds the time of the two parts to it.
void upload_levels(const vk::Context& context, const vk::Buffer& staging, const vk::Image& target,
                   const LevelReader& read, UploadSplit* split = nullptr);

} // namespace render
