// Vulkan results are named in error messages, the newest ones too, and unnamed codes still say
// which they were.
#include <string>

#include <gtest/gtest.h>

#include "vk/check.h"

namespace {

TEST(ResultName, NamesCoreAndExtensionResults) {
    EXPECT_STREQ(vk::result_name(VK_SUCCESS), "VK_SUCCESS");
    EXPECT_STREQ(vk::result_name(VK_ERROR_OUT_OF_DEVICE_MEMORY), "VK_ERROR_OUT_OF_DEVICE_MEMORY");
    EXPECT_STREQ(vk::result_name(VK_ERROR_UNKNOWN), "VK_ERROR_UNKNOWN");
    EXPECT_STREQ(vk::result_name(VK_ERROR_FRAGMENTATION), "VK_ERROR_FRAGMENTATION");
    EXPECT_STREQ(vk::result_name(VK_ERROR_VALIDATION_FAILED_EXT), "VK_ERROR_VALIDATION_FAILED_EXT");
    EXPECT_STREQ(vk::result_name(VK_PIPELINE_COMPILE_REQUIRED), "VK_PIPELINE_COMPILE_REQUIRED");
    EXPECT_STREQ(vk::result_name(VK_ERROR_COMPRESSION_EXHAUSTED_EXT), "VK_ERROR_COMPRESSION_EXHAUSTED_EXT");
}

// Every core code from -13 to 5 has a name (none falls through to the numeric fallback).
TEST(ResultName, EveryCoreCodeHasAName) {
    for (int code = VK_ERROR_UNKNOWN; code <= VK_INCOMPLETE; ++code)
        EXPECT_EQ(std::string(vk::result_name(static_cast<VkResult>(code))).rfind("VK_", 0), 0u) << code;
}

TEST(ResultName, AnUnknownCodeIsShownAsItsNumber) {
    EXPECT_STREQ(vk::result_name(static_cast<VkResult>(-1234567)), "VkResult -1234567");
}

TEST(VulkanError, NamesTheCallAndTheResult) {
    try {
        VK_CHECK_RESULT(VK_ERROR_DEVICE_LOST, "vkQueueSubmit2");
        FAIL() << "no exception";
    } catch (const vk::VulkanError& e) {
        EXPECT_EQ(e.result, VK_ERROR_DEVICE_LOST);
        std::string message = e.what();
        EXPECT_NE(message.find("vkQueueSubmit2 returned VK_ERROR_DEVICE_LOST (the GPU device was lost)"),
                  std::string::npos)
            << message;
    }
}

} // namespace
