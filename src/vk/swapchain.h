// A swapchain for a surface, recreated on resize, out-of-date and suboptimal.
#pragma once
#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/context.h"
#include "vk/owned.h"

namespace vk {

class Swapchain {
public:
    Swapchain(const Context& context, VkPresentModeKHR preferred_mode);
    ~Swapchain();
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    // An sRGB format when the surface offers one; fixed for the swapchain's life.
    VkFormat format() const { return format_; }
    VkExtent2D extent() const { return extent_; }
    VkPresentModeKHR present_mode() const { return present_mode_; }
    uint32_t image_count() const { return static_cast<uint32_t>(images_.size()); }
    VkImage image(uint32_t i) const { return images_[i]; }
    VkImageView view(uint32_t i) const { return views_[i].get(); }
    // Signalled when image i may be presented (one per image: presentation holds it until reuse).
    VkSemaphore render_finished(uint32_t i) const { return render_finished_[i].get(); }

    // (Re)creates for the window's framebuffer size; returns false while that size is 0x0
    // (minimised), in which case the caller waits and tries again.
    bool recreate(VkExtent2D framebuffer_size);
    // Returns false when the swapchain must be recreated first.
    bool acquire(VkSemaphore image_available, uint32_t& index);
    // Returns false when the swapchain must be recreated.
    bool present(uint32_t index);

private:
    const Context& context_;
    OwnedSwapchain swapchain_; // declared before its views: destroyed after them
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    VkColorSpaceKHR color_space_ = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
    VkPresentModeKHR present_mode_ = VK_PRESENT_MODE_FIFO_KHR;
    VkExtent2D extent_{};
    std::vector<VkImage> images_;
    std::vector<OwnedImageView> views_;
    std::vector<OwnedSemaphore> render_finished_;
};

} // namespace vk
