// Vulkan failures. VK_CHECK is active in every build: it names the call, the file and line and
// the VkResult, and throws vk::VulkanError, which the front end turns into exit code 4.
#pragma once
#include <stdexcept>
#include <string>

#include <vulkan/vulkan.h>

namespace vk {

class VulkanError : public std::runtime_error {
public:
    VulkanError(const std::string& message, VkResult result) : std::runtime_error(message), result(result) {}
    VkResult result;
};

const char* result_name(VkResult result);

// Fault injection for the tests (VKPHONG_FAIL_VK_CALL=N in the environment): the Nth Vulkan call
// made through VK_CALL or VK_CHECK in this process is not made and returns
// VK_ERROR_OUT_OF_HOST_MEMORY instead, so every creation and allocation can be made to fail in
// turn. Without the variable this is one relaxed atomic increment per call.
bool inject_failure();

[[noreturn]] void throw_vk_error(VkResult result, const char* call, const char* file, int line);

} // namespace vk

// The result of `call`, unless fault injection fails it first (then `call` is not evaluated).
#define VK_CALL(call) (::vk::inject_failure() ? VK_ERROR_OUT_OF_HOST_MEMORY : (call))

// Throws VulkanError naming `call_text` unless `result` is VK_SUCCESS (for results already obtained).
#define VK_CHECK_RESULT(result, call_text)                                                                   \
    do {                                                                                                     \
        VkResult vk_check_result_ = (result);                                                                \
        if (vk_check_result_ != VK_SUCCESS)                                                                  \
            ::vk::throw_vk_error(vk_check_result_, call_text, __FILE__, __LINE__);                           \
    } while (0)

#define VK_CHECK(call) VK_CHECK_RESULT(VK_CALL(call), #call)
