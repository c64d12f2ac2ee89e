#include "app/version.h"

#include <exception>

#include <vulkan/vulkan.h>

#include "vk/context.h"
#include "vkphong_revision.h" // written by cmake/write_revision.cmake at every build
#if VKPHONG_SHADER_RELOAD
#include <glslang/build_info.h>
#endif

namespace app {
namespace {

std::string vulkan_version(uint32_t version) {
    return std::to_string(VK_API_VERSION_MAJOR(version)) + "." + std::to_string(VK_API_VERSION_MINOR(version)) +
           "." + std::to_string(VK_API_VERSION_PATCH(version));
}

} // namespace

std::string version_line() {
    return "vkphong " VKPHONG_VERSION " (git " VKPHONG_REVISION ")";
}

std::string runtime_versions() {
    std::string report;
    uint32_t loader = 0;
    if (vkEnumerateInstanceVersion(&loader) == VK_SUCCESS)
        report += "Vulkan loader " + vulkan_version(loader) + "\n";
    try {
        const vk::Context context(vk::ContextOptions{});
        report += context.device_report;
        report += "device Vulkan " + vulkan_version(context.properties.apiVersion) + "\n";
    } catch (const std::exception& e) {
        report += std::string("no usable Vulkan device: ") + e.what() + "\n";
    }
#if VKPHONG_SHADER_RELOAD
    report += "glslang " + std::to_string(GLSLANG_VERSION_MAJOR) + "." + std::to_string(GLSLANG_VERSION_MINOR) + "." +
              std::to_string(GLSLANG_VERSION_PATCH) + " (built in, for the viewer's shader reload)\n";
#else
    report += "glslang: not built in (no shader reload)\n";
#endif
    return report;
}

} // namespace app
