// Memory type choice on made-up memory properties: the read-back buffer wants host-cached,
// host-coherent memory and must still get host-visible memory where no such type exists.
#include <gtest/gtest.h>

#include "vk/context.h"

namespace {

constexpr VkMemoryPropertyFlags DEVICE = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
constexpr VkMemoryPropertyFlags VISIBLE = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
constexpr VkMemoryPropertyFlags COHERENT = VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
constexpr VkMemoryPropertyFlags CACHED = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;

VkPhysicalDeviceMemoryProperties types(std::initializer_list<VkMemoryPropertyFlags> flags) {
    VkPhysicalDeviceMemoryProperties properties{};
    for (VkMemoryPropertyFlags f : flags)
        properties.memoryTypes[properties.memoryTypeCount++].propertyFlags = f;
    return properties;
}

TEST(MemoryType, PrefersATypeWithThePreferredFlags) {
    auto properties = types({DEVICE, VISIBLE | COHERENT, VISIBLE | COHERENT | CACHED});
    EXPECT_EQ(vk::choose_memory_type(properties, ~0u, VISIBLE, CACHED | COHERENT), 2u);
}

TEST(MemoryType, FallsBackToTheRequiredFlagsAlone) {
    // A discrete GPU's typical host types: coherent uncached, and cached without coherence.
    auto properties = types({DEVICE, VISIBLE | COHERENT, VISIBLE | CACHED});
    EXPECT_EQ(vk::choose_memory_type(properties, ~0u, VISIBLE, CACHED | COHERENT), 1u);
}

TEST(MemoryType, OnlyTypesTheResourceAllows) {
    auto properties = types({VISIBLE | COHERENT | CACHED, VISIBLE});
    EXPECT_EQ(vk::choose_memory_type(properties, 0b10u, VISIBLE, CACHED | COHERENT), 1u);
    EXPECT_EQ(vk::choose_memory_type(properties, 0b01u, DEVICE), std::nullopt);
}

} // namespace
