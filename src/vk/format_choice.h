// The depth formats vkphong renders with, read from the device. Vulkan guarantees D16_UNORM as a
// sampled depth attachment and one of X8_D24_UNORM_PACK32 and D32_SFLOAT as a depth attachment,
// but not D32_SFLOAT, the precision preferred here. The choice is made on plain format features so
// that tests can feed it fake devices; vk::Context asks the driver.
#pragma once
#include <functional>

#include <vulkan/vulkan.h>

namespace vk {

struct DepthFormats {
    VkFormat attachment = VK_FORMAT_D32_SFLOAT; // the depth of the lit pass
    VkFormat shadow_map = VK_FORMAT_D32_SFLOAT; // rendered as a depth attachment, then sampled with comparison
};

// The features a format has with optimal tiling (VkFormatProperties3, so that depth comparison
// is among them).
using FormatFeatures = std::function<VkFormatFeatureFlags2(VkFormat)>;

// The first of D32_SFLOAT, X8_D24_UNORM_PACK32, D16_UNORM that can be a depth attachment; for
// shadow maps the first of D32_SFLOAT, D16_UNORM that can also be sampled with depth comparison
// (a comparison sampler may filter linearly whatever the format's filter features say).
DepthFormats choose_depth_formats(const FormatFeatures& features);

} // namespace vk
