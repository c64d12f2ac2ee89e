#include "render/offscreen.h"

namespace render {

OffscreenTarget::OffscreenTarget(const vk::Context& context, VkExtent2D extent, VkSampleCountFlagBits samples)
    : extent_(extent), color_(context, {extent, COLOR_FORMAT,
                                        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                        VK_IMAGE_ASPECT_COLOR_BIT, 1}),
      attachments_(context, extent, COLOR_FORMAT, samples), readback_(context, extent, COLOR_FORMAT) {}

} // namespace render
