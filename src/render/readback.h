// The one GPU-to-CPU path for rendered frames (the headless target and the viewer's screenshot):
// the image-to-buffer copy, the COPY -> HOST barrier that the host's read after the fence needs,
// then the read, swizzled to RGBA where the image is BGRA.
#pragma once
#include <cstdint>
#include <vector>

#include "vk/context.h"
#include "vk/resources.h"

namespace render {

class Readback {
public:
    Readback() = default;
    // For colour images of this extent and format (8 bits per channel, RGBA or BGRA order).
    Readback(const vk::Context& context, VkExtent2D extent, VkFormat format);

    // Records the copy of a just-rendered image, moving it from COLOR_ATTACHMENT_OPTIMAL to
    // TRANSFER_SRC_OPTIMAL (where it stays).
    void record(VkCommandBuffer cmd, VkImage image) const;
    // Once the submission's fence has signalled: RGBA8 rows, top to bottom.
    void read(std::vector<uint8_t>& rgba) const;

    VkExtent2D extent() const { return extent_; }

private:
    VkExtent2D extent_{};
    bool bgra_ = false;
    // Host-cached memory where the device has it: the read is a CPU copy of every byte, which
    // uncached (write-combined) memory makes slow.
    vk::Buffer buffer_;
};

} // namespace render
