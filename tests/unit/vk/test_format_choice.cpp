// Depth format choice on made-up format features: D32_SFLOAT where the device has it, and the
// formats the specification guarantees where it does not.
#include <map>

#include <gtest/gtest.h>

#include "vk/format_choice.h"

namespace {

constexpr VkFormatFeatureFlags2 ATTACHMENT = VK_FORMAT_FEATURE_2_DEPTH_STENCIL_ATTACHMENT_BIT;
constexpr VkFormatFeatureFlags2 SAMPLED = VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_BIT;
constexpr VkFormatFeatureFlags2 COMPARISON = VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_DEPTH_COMPARISON_BIT;

vk::FormatFeatures device(std::map<VkFormat, VkFormatFeatureFlags2> formats) {
    return [formats](VkFormat format) {
        auto it = formats.find(format);
        return it == formats.end() ? VkFormatFeatureFlags2(0) : it->second;
    };
}

TEST(DepthFormats, PrefersD32ForBoth) {
    // lavapipe and SwiftShader: every depth format can do everything asked here.
    vk::DepthFormats chosen = vk::choose_depth_formats(device({
        {VK_FORMAT_D32_SFLOAT, ATTACHMENT | SAMPLED | COMPARISON},
        {VK_FORMAT_D16_UNORM, ATTACHMENT | SAMPLED | COMPARISON},
    }));
    EXPECT_EQ(chosen.attachment, VK_FORMAT_D32_SFLOAT);
    EXPECT_EQ(chosen.shadow_map, VK_FORMAT_D32_SFLOAT);
}

TEST(DepthFormats, WithoutD32TakesD24ForTheAttachmentAndD16ForShadows) {
    // D24 as the only 24/32-bit depth, and it cannot be sampled here.
    vk::DepthFormats chosen = vk::choose_depth_formats(device({
        {VK_FORMAT_X8_D24_UNORM_PACK32, ATTACHMENT},
        {VK_FORMAT_D16_UNORM, ATTACHMENT | SAMPLED | COMPARISON},
    }));
    EXPECT_EQ(chosen.attachment, VK_FORMAT_X8_D24_UNORM_PACK32);
    EXPECT_EQ(chosen.shadow_map, VK_FORMAT_D16_UNORM);
}

TEST(DepthFormats, ShadowMapsNeedDepthComparison) {
    vk::DepthFormats chosen = vk::choose_depth_formats(device({
        {VK_FORMAT_D32_SFLOAT, ATTACHMENT | SAMPLED},
        {VK_FORMAT_D16_UNORM, ATTACHMENT | SAMPLED | COMPARISON},
    }));
    EXPECT_EQ(chosen.attachment, VK_FORMAT_D32_SFLOAT);
    EXPECT_EQ(chosen.shadow_map, VK_FORMAT_D16_UNORM);
}

} // namespace
