#include "vk/format_choice.h"

#include <initializer_list>

namespace vk {

DepthFormats choose_depth_formats(const FormatFeatures& features) {
    constexpr VkFormatFeatureFlags2 ATTACHMENT = VK_FORMAT_FEATURE_2_DEPTH_STENCIL_ATTACHMENT_BIT;
    constexpr VkFormatFeatureFlags2 COMPARED =
        ATTACHMENT | VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_DEPTH_COMPARISON_BIT;
    // D16_UNORM when nothing qualifies: the specification guarantees it, so only a broken driver
    // gets there, and its error then comes from creating the image.
    auto first_with = [&](std::initializer_list<VkFormat> candidates, VkFormatFeatureFlags2 needed) {
        for (VkFormat format : candidates)
            if ((features(format) & needed) == needed)
                return format;
        return VK_FORMAT_D16_UNORM;
    };
    return {first_with({VK_FORMAT_D32_SFLOAT, VK_FORMAT_X8_D24_UNORM_PACK32, VK_FORMAT_D16_UNORM}, ATTACHMENT),
            first_with({VK_FORMAT_D32_SFLOAT, VK_FORMAT_D16_UNORM}, COMPARED)};
}

} // namespace vk
