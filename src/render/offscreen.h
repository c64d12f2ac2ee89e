// An offscreen R8G8B8A8_SRGB colour + depth target and the read-back of its frames: the headless
// path. The sRGB target makes the read-back bytes display-ready.
#pragma once
#include <cstdint>
#include <vector>

#include "render/attachments.h"
#include "render/readback.h"
#include "render/renderer.h"
#include "vk/context.h"
#include "vk/resources.h"

namespace render {

class OffscreenTarget {
public:
    static constexpr VkFormat COLOR_FORMAT = VK_FORMAT_R8G8B8A8_SRGB;

    OffscreenTarget(const vk::Context& context, VkExtent2D extent,
                    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);

    Target target() const { return attachments_.target(color_.handle(), color_.view()); }
    VkExtent2D extent() const { return extent_; }
    // Records the copy of the rendered colour image to the host.
    void record_readback(VkCommandBuffer cmd) const { readback_.record(cmd, color_.handle()); }
    // After the frame's fence: the pixels (rows top to bottom, RGBA8).
    void read_pixels(std::vector<uint8_t>& out) const { readback_.read(out); }

private:
    VkExtent2D extent_;
    vk::Image color_;
    FrameAttachments attachments_;
    Readback readback_;
};

} // namespace render
