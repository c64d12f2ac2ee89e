#include "render/attachments.h"

namespace render {

VkSampleCountFlags supported_sample_counts(const vk::Context& context) {
    const VkPhysicalDeviceLimits& limits = context.properties.limits;
    return limits.framebufferColorSampleCounts & limits.framebufferDepthSampleCounts;
}

FrameAttachments::FrameAttachments(const vk::Context& context, VkExtent2D extent, VkFormat color_format,
                                   VkSampleCountFlagBits samples)
    : extent_(extent),
      depth_(context, {extent, context.depth_formats.attachment, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                       VK_IMAGE_ASPECT_DEPTH_BIT, 1, samples}) {
    if (samples != VK_SAMPLE_COUNT_1_BIT)
        msaa_ = vk::Image(context, {extent, color_format,
                                    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT,
                                    VK_IMAGE_ASPECT_COLOR_BIT, 1, samples});
}

Target FrameAttachments::target(VkImage color_image, VkImageView color_view) const {
    return {color_image, color_view, depth_.handle(), depth_.view(), extent_, msaa_.handle(), msaa_.view()};
}

} // namespace render
