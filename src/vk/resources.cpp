#include "vk/resources.h"

#include <algorithm>
#include <bit>

#include "base/heap.h"
#include "vk/check.h"

namespace vk {

Buffer::Buffer(const Context& context, VkDeviceSize size, VkBufferUsageFlags usage,
               VkMemoryPropertyFlags memory, VkMemoryPropertyFlags preferred)
    : context_(&context), size_(size) {
    try {
        create(usage, memory, preferred);
    } catch (...) {
        reset(); // a failed allocation must not leak the buffer it was for
        throw;
    }
}

void Buffer::create(VkBufferUsageFlags usage, VkMemoryPropertyFlags memory, VkMemoryPropertyFlags preferred) {
    VkDevice device = context_->device();
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size_;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VK_CHECK(vkCreateBuffer(device, &info, nullptr, &buffer_));
    VkMemoryRequirements requirements;
    vkGetBufferMemoryRequirements(device, buffer_, &requirements);
    uint32_t type = 0;
    memory_ = context_->allocate_memory(requirements, memory, preferred, &type);
    memory_size_ = requirements.size;
    coherent_ = context_->memory_properties.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    VK_CHECK(vkBindBufferMemory(device, buffer_, memory_, 0));
    if (memory & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT)
        VK_CHECK(vkMapMemory(device, memory_, 0, VK_WHOLE_SIZE, 0, &mapped_));
}

Buffer& Buffer::operator=(Buffer&& other) noexcept {
    if (this != &other) {
        reset();
        context_ = std::exchange(other.context_, nullptr);
        buffer_ = std::exchange(other.buffer_, VK_NULL_HANDLE);
        memory_ = std::exchange(other.memory_, VK_NULL_HANDLE);
        memory_size_ = std::exchange(other.memory_size_, 0);
        size_ = std::exchange(other.size_, 0);
        mapped_ = std::exchange(other.mapped_, nullptr);
        coherent_ = other.coherent_;
    }
    return *this;
}

void Buffer::invalidate() const {
    if (coherent_ || !mapped_)
        return;
    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
    range.memory = memory_;
    range.offset = 0;
    range.size = VK_WHOLE_SIZE;
    VK_CHECK(vkInvalidateMappedMemoryRanges(context_->device(), 1, &range));
}

void Buffer::reset() {
    if (!context_)
        return;
    vkDestroyBuffer(context_->device(), buffer_, nullptr);
    context_->free_memory(memory_, memory_size_);
    context_ = nullptr;
}

Image::Image(const Context& context, const ImageDesc& desc) : context_(&context), desc_(desc) {
    try {
        create();
    } catch (...) {
        reset(); // a failed allocation must not leak the image it was for
        throw;
    }
}

void Image::create() {
    const ImageDesc& desc = desc_;
    VkDevice device = context_->device();
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = desc.format;
    info.extent = {desc.extent.width, desc.extent.height, 1};
    info.mipLevels = desc.mip_levels;
    info.arrayLayers = desc.layers;
    info.samples = desc.samples;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = desc.usage;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    if (desc.cube)
        info.flags = VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT;
    VK_CHECK(vkCreateImage(device, &info, nullptr, &image_));
    VkMemoryRequirements requirements;
    vkGetImageMemoryRequirements(device, image_, &requirements);
    uint32_t type = 0;
    memory_ = context_->allocate_memory(requirements, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0, &type);
    memory_size_ = requirements.size;
    VK_CHECK(vkBindImageMemory(device, image_, memory_, 0));
    // Where device memory is host memory (a CPU driver, lavapipe), the copies and draws that first
    // write the image fault its pages in; advised for huge pages before that, they fault a 2 MiB
    // page at a time (the helmet's buffer-to-image copies: about 150 ms of CPU against 30).
    if (requirements.size >= base::HUGE_PAGE_BYTES &&
        context_->memory_properties.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) {
        void* mapped = nullptr;
        VK_CHECK(vkMapMemory(device, memory_, 0, VK_WHOLE_SIZE, 0, &mapped));
        base::advise_huge_pages(mapped, size_t(requirements.size));
        vkUnmapMemory(device, memory_);
    }

    VkImageViewCreateInfo view_info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view_info.image = image_;
    view_info.viewType = desc.cube                    ? VK_IMAGE_VIEW_TYPE_CUBE_ARRAY
                         : desc.layers > 1 || desc.array ? VK_IMAGE_VIEW_TYPE_2D_ARRAY
                                                         : VK_IMAGE_VIEW_TYPE_2D;
    view_info.format = desc.format;
    view_info.subresourceRange = {desc.aspect, 0, desc.mip_levels, 0, desc.layers};
    VK_CHECK(vkCreateImageView(device, &view_info, nullptr, &view_));
}

Image& Image::operator=(Image&& other) noexcept {
    if (this != &other) {
        reset();
        context_ = std::exchange(other.context_, nullptr);
        image_ = std::exchange(other.image_, VK_NULL_HANDLE);
        memory_ = std::exchange(other.memory_, VK_NULL_HANDLE);
        memory_size_ = std::exchange(other.memory_size_, 0);
        view_ = std::exchange(other.view_, VK_NULL_HANDLE);
        desc_ = other.desc_;
    }
    return *this;
}

void Image::reset() {
    if (!context_)
        return;
    vkDestroyImageView(context_->device(), view_, nullptr);
    vkDestroyImage(context_->device(), image_, nullptr);
    context_->free_memory(memory_, memory_size_);
    context_ = nullptr;
}

uint32_t full_mip_count(VkExtent2D extent) {
    return static_cast<uint32_t>(std::bit_width(std::max(extent.width, extent.height)));
}

void transition(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, const Transition& t,
                uint32_t base_mip, uint32_t mip_count, uint32_t base_layer, uint32_t layer_count) {
    VkImageMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    barrier.srcStageMask = t.src_stage;
    barrier.srcAccessMask = t.src_access;
    barrier.dstStageMask = t.dst_stage;
    barrier.dstAccessMask = t.dst_access;
    barrier.oldLayout = t.from;
    barrier.newLayout = t.to;
    barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.image = image;
    barrier.subresourceRange = {aspect, base_mip, mip_count, base_layer, layer_count};
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.imageMemoryBarrierCount = 1;
    dependency.pImageMemoryBarriers = &barrier;
    vkCmdPipelineBarrier2(cmd, &dependency);
}

} // namespace vk
