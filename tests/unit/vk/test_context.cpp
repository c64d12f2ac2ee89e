// The Vulkan device layer on the machine's driver (lavapipe in CI).
#include <atomic>
#include <string>

#include <gtest/gtest.h>

#include "vk/check.h"
#include "vk/context.h"
#include "vk/resources.h"

namespace {

vk::ContextOptions validated(std::atomic<uint32_t>& messages) {
    vk::ContextOptions options;
    options.validation = true;
    options.validation_messages = &messages;
    return options;
}

TEST(Context, CleanUseReportsNoValidationMessages) {
    std::atomic<uint32_t> messages{0};
    {
        vk::Context context(validated(messages));
        vk::Buffer buffer(context, 256, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                          VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
        vk::Image image(
            context,
            {{16, 16}, VK_FORMAT_R8G8B8A8_SRGB, VK_IMAGE_USAGE_SAMPLED_BIT, VK_IMAGE_ASPECT_COLOR_BIT, 5});
        EXPECT_NE(buffer.mapped(), nullptr);
        EXPECT_EQ(image.desc().mip_levels, vk::full_mip_count({16, 16}));
    }
    EXPECT_EQ(messages.load(), 0u);
}

// The counter behind exit code 3 must see real validation errors: a zero-sized buffer breaks
// VUID-VkBufferCreateInfo-size-00912. The message must also be printed as one; it is captured
// here, because a validation line in a test's output fails the test (tests/CMakeLists.txt).
TEST(Context, ValidationErrorsAreCounted) {
    std::atomic<uint32_t> messages{0};
    testing::internal::CaptureStderr();
    {
        vk::Context context(validated(messages));
        VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
        info.size = 0;
        info.usage = VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT;
        VkBuffer buffer = VK_NULL_HANDLE;
        if (vkCreateBuffer(context.device(), &info, nullptr, &buffer) == VK_SUCCESS)
            vkDestroyBuffer(context.device(), buffer, nullptr);
    }
    const std::string printed = testing::internal::GetCapturedStderr();
    EXPECT_GE(messages.load(), 1u);
    EXPECT_NE(printed.find("validation error: "), std::string::npos) << printed;
    EXPECT_NE(printed.find("VUID-VkBufferCreateInfo-size-00912"), std::string::npos) << printed;
}

TEST(Context, FullMipChainReachesOnePixel) {
    EXPECT_EQ(vk::full_mip_count({1, 1}), 1u);
    EXPECT_EQ(vk::full_mip_count({2048, 2048}), 12u);
    EXPECT_EQ(vk::full_mip_count({640, 3}), 10u);
}

TEST(Context, UnknownDeviceNameIsAVulkanError) {
    vk::ContextOptions options;
    options.device_selector = "no-such-device";
    EXPECT_THROW(vk::Context context(options), vk::VulkanError);
}

} // namespace
