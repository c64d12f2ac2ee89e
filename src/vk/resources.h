// Buffers and images with their own memory: small move-only owners.
#pragma once
#include <cstdint>
#include <span>
#include <utility>

#include <vulkan/vulkan.h>

#include "vk/context.h"

namespace vk {

class Buffer {
public:
    Buffer() = default;
    // The memory type has all of `memory` and, where one is offered, all of `preferred` too.
    // Host-visible memory is mapped for the buffer's whole life (persistently mapped).
    Buffer(const Context& context, VkDeviceSize size, VkBufferUsageFlags usage, VkMemoryPropertyFlags memory,
           VkMemoryPropertyFlags preferred = 0);
    ~Buffer() { reset(); }
    Buffer(Buffer&& other) noexcept { *this = std::move(other); }
    Buffer& operator=(Buffer&& other) noexcept;

    VkBuffer handle() const { return buffer_; }
    VkDeviceSize size() const { return size_; }
    void* mapped() const { return mapped_; } // nullptr unless host-visible
    // Makes device writes visible to the host's reads of the mapping (after a HOST_READ barrier
    // and the fence); a no-op for host-coherent memory.
    void invalidate() const;

private:
    void create(VkBufferUsageFlags usage, VkMemoryPropertyFlags memory, VkMemoryPropertyFlags preferred);
    void reset();
    const Context* context_ = nullptr;
    VkBuffer buffer_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkDeviceSize memory_size_ = 0;
    VkDeviceSize size_ = 0;
    void* mapped_ = nullptr;
    bool coherent_ = true;
};

struct ImageDesc {
    VkExtent2D extent{1, 1};
    VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
    VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT;
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
    uint32_t mip_levels = 1;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT; // above 1: a multisampled attachment
    uint32_t layers = 1; // more than 1: an array image, and its view is a 2D array view
    bool array = false;  // a 2D array view however many layers (a shader's sampler2DArray*)
    bool cube = false;   // layers is a multiple of 6: the view is a cube array (imageCubeArray)
};

// A 2D device-local image and a view of all its mip levels and layers.
class Image {
public:
    Image() = default;
    Image(const Context& context, const ImageDesc& desc);
    ~Image() { reset(); }
    Image(Image&& other) noexcept { *this = std::move(other); }
    Image& operator=(Image&& other) noexcept;

    VkImage handle() const { return image_; }
    VkImageView view() const { return view_; }
    const ImageDesc& desc() const { return desc_; }

private:
    void create();
    void reset();
    const Context* context_ = nullptr;
    VkImage image_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkDeviceSize memory_size_ = 0;
    VkImageView view_ = VK_NULL_HANDLE;
    ImageDesc desc_;
};

// Number of levels in a full mip chain down to 1x1.
uint32_t full_mip_count(VkExtent2D extent);

// An image layout transition (synchronization2), for the whole image or some of its mip levels and layers.
struct Transition {
    VkImageLayout from = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImageLayout to = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags2 src_stage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 src_access = VK_ACCESS_2_NONE;
    VkPipelineStageFlags2 dst_stage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 dst_access = VK_ACCESS_2_NONE;
};
void transition(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, const Transition& t,
                uint32_t base_mip = 0, uint32_t mip_count = VK_REMAINING_MIP_LEVELS, uint32_t base_layer = 0,
                uint32_t layer_count = VK_REMAINING_ARRAY_LAYERS);

} // namespace vk
