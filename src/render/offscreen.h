// An offscreen R8G8B8A8_SRGB colour + depth target and the host-visible buffer its frames are
// copied into: the headless path. The sRGB target makes the read-back bytes display-ready.
#pragma once
#include <cstdint>
#include <vector>

#include "render/renderer.h"
#include "vk/context.h"
#include "vk/resources.h"

namespace render {

class OffscreenTarget {
public:
    static constexpr VkFormat COLOR_FORMAT = VK_FORMAT_R8G8B8A8_SRGB;

    OffscreenTarget(const vk::Context& context, VkExtent2D extent);

    Target target() const;
    VkExtent2D extent() const { return extent_; }
    // Records the copy of the rendered colour image into the read-back buffer.
    void record_readback(VkCommandBuffer cmd);
    // After the frame's fence: copies the pixels out (rows top to bottom, RGBA8).
    void read_pixels(std::vector<uint8_t>& out) const;

private:
    VkExtent2D extent_;
    vk::Image color_;
    vk::Image depth_;
    vk::Buffer readback_;
    bool rendered_once_ = false;
};

} // namespace render
