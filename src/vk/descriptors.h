// Descriptor set layouts and writes, spelled out binding by binding at the call site.
#pragma once
#include <cstdint>
#include <initializer_list>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/owned.h"

namespace vk {

struct LayoutBinding {
    uint32_t binding;
    VkDescriptorType type;
    VkShaderStageFlags stages;
};

OwnedDescriptorSetLayout create_set_layout(VkDevice device, std::initializer_list<LayoutBinding> bindings);

// A pool for at most `max_sets` sets holding, together, at most the descriptors of `sizes`.
OwnedDescriptorPool create_descriptor_pool(VkDevice device, uint32_t max_sets,
                                           std::initializer_list<VkDescriptorPoolSize> sizes);

VkDescriptorSet allocate_set(VkDevice device, VkDescriptorPool pool, VkDescriptorSetLayout layout);

// Collects buffer and image writes for one set, then applies them in one vkUpdateDescriptorSets.
class DescriptorWriter {
public:
    DescriptorWriter& uniform_buffer(uint32_t binding, VkBuffer buffer, VkDeviceSize offset,
                                     VkDeviceSize range);
    DescriptorWriter& storage_buffer(uint32_t binding, VkBuffer buffer, VkDeviceSize offset,
                                     VkDeviceSize range);
    DescriptorWriter& sampled_image(uint32_t binding, VkImageView view, VkSampler sampler);
    DescriptorWriter& storage_image(uint32_t binding, VkImageView view); // in GENERAL layout
    void write(VkDevice device, VkDescriptorSet set);

private:
    struct Entry {
        uint32_t binding;
        VkDescriptorType type;
        VkDescriptorBufferInfo buffer;
        VkDescriptorImageInfo image;
    };
    std::vector<Entry> entries_;
};

} // namespace vk
