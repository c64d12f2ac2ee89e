#include "vk/swapchain.h"

#include <algorithm>

#include "vk/check.h"

namespace vk {

Swapchain::Swapchain(const Context& context, VkPresentModeKHR preferred_mode) : context_(context) {
    uint32_t count = 0;
    VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(context.physical_device(), context.surface(), &count, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(count);
    VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(context.physical_device(), context.surface(), &count,
                                                  formats.data()));
    if (formats.empty())
        throw VulkanError("the window surface offers no formats", VK_ERROR_FORMAT_NOT_SUPPORTED);
    format_ = formats[0].format;
    color_space_ = formats[0].colorSpace;
    for (const VkSurfaceFormatKHR& f : formats) {
        if ((f.format == VK_FORMAT_B8G8R8A8_SRGB || f.format == VK_FORMAT_R8G8B8A8_SRGB) &&
            f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
            format_ = f.format;
            color_space_ = f.colorSpace;
            break;
        }
    }
    VK_CHECK(
        vkGetPhysicalDeviceSurfacePresentModesKHR(context.physical_device(), context.surface(), &count, nullptr));
    std::vector<VkPresentModeKHR> modes(count);
    VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(context.physical_device(), context.surface(), &count,
                                                       modes.data()));
    // FIFO is always supported; it is the fallback for a mode the surface lacks.
    if (std::find(modes.begin(), modes.end(), preferred_mode) != modes.end())
        present_mode_ = preferred_mode;
}

Swapchain::~Swapchain() {
    vkDeviceWaitIdle(context_.device()); // presentation may still read the images and semaphores
}

bool Swapchain::recreate(VkExtent2D framebuffer_size) {
    VkSurfaceCapabilitiesKHR caps;
    VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(context_.physical_device(), context_.surface(), &caps));
    VkExtent2D extent = caps.currentExtent;
    if (extent.width == UINT32_MAX) {
        extent.width =
            std::clamp(framebuffer_size.width, caps.minImageExtent.width, caps.maxImageExtent.width);
        extent.height =
            std::clamp(framebuffer_size.height, caps.minImageExtent.height, caps.maxImageExtent.height);
    }
    if (extent.width == 0 || extent.height == 0)
        return false;

    vkDeviceWaitIdle(context_.device());
    uint32_t image_count = caps.minImageCount + 1;
    if (caps.maxImageCount > 0)
        image_count = std::min(image_count, caps.maxImageCount);
    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = context_.surface();
    info.minImageCount = image_count;
    info.imageFormat = format_;
    info.imageColorSpace = color_space_;
    info.imageExtent = extent;
    info.imageArrayLayers = 1;
    // Transfer source for screenshots.
    info.imageUsage =
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    info.presentMode = present_mode_;
    info.clipped = VK_TRUE;
    info.oldSwapchain = swapchain_.get();
    VkSwapchainKHR created = VK_NULL_HANDLE;
    VK_CHECK(vkCreateSwapchainKHR(context_.device(), &info, nullptr, &created));
    views_.clear();
    images_.clear();
    swapchain_ = {context_.device(), created};
    extent_ = extent;

    uint32_t count = 0;
    VK_CHECK(vkGetSwapchainImagesKHR(context_.device(), swapchain_.get(), &count, nullptr));
    images_.resize(count);
    VK_CHECK(vkGetSwapchainImagesKHR(context_.device(), swapchain_.get(), &count, images_.data()));
    for (VkImage image : images_) {
        VkImageViewCreateInfo view_info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        view_info.image = image;
        view_info.viewType = VK_IMAGE_VIEW_TYPE_2D;
        view_info.format = format_;
        view_info.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        VkImageView view = VK_NULL_HANDLE;
        VK_CHECK(vkCreateImageView(context_.device(), &view_info, nullptr, &view));
        views_.emplace_back(context_.device(), view);
    }
    while (render_finished_.size() < count)
        render_finished_.push_back(create_semaphore(context_.device()));
    return true;
}

bool Swapchain::acquire(VkSemaphore image_available, uint32_t& index) {
    VkResult result = VK_CALL(vkAcquireNextImageKHR(context_.device(), swapchain_.get(), UINT64_MAX,
                                                    image_available, VK_NULL_HANDLE, &index));
    if (result == VK_ERROR_OUT_OF_DATE_KHR)
        return false;
    if (result != VK_SUBOPTIMAL_KHR) // suboptimal still acquired: draw it, recreate after present
        VK_CHECK_RESULT(result, "vkAcquireNextImageKHR");
    return true;
}

bool Swapchain::present(uint32_t index) {
    VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    info.waitSemaphoreCount = 1;
    VkSemaphore wait = render_finished_[index].get();
    VkSwapchainKHR swapchain = swapchain_.get();
    info.pWaitSemaphores = &wait;
    info.swapchainCount = 1;
    info.pSwapchains = &swapchain;
    info.pImageIndices = &index;
    VkResult result = VK_CALL(vkQueuePresentKHR(context_.queue(), &info));
    if (result == VK_ERROR_OUT_OF_DATE_KHR || result == VK_SUBOPTIMAL_KHR)
        return false;
    VK_CHECK_RESULT(result, "vkQueuePresentKHR");
    return true;
}

} // namespace vk
