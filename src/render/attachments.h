// The attachments a frame draws into besides its colour image: the depth image and, with MSAA, the
// multisampled colour image that is resolved into the colour image. Made per target size.
#pragma once
#include <vulkan/vulkan.h>

#include "render/renderer.h"
#include "vk/context.h"
#include "vk/resources.h"

namespace render {

// The sample counts the device can render into with the renderer's colour and depth formats.
VkSampleCountFlags supported_sample_counts(const vk::Context& context);

class FrameAttachments {
public:
    FrameAttachments() = default;
    FrameAttachments(const vk::Context& context, VkExtent2D extent, VkFormat color_format,
                     VkSampleCountFlagBits samples);

    // The target drawing into `color_image` (single-sampled, `extent` in size) with these attachments.
    Target target(VkImage color_image, VkImageView color_view) const;

private:
    VkExtent2D extent_{};
    vk::Image depth_;
    vk::Image msaa_; // empty with one sample
};

} // namespace render
