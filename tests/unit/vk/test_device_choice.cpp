// Device choice on fake device descriptions: the ranking, each "why not" reason and --device, with
// no driver involved.
#include <gtest/gtest.h>

#include "vk/device_choice.h"

namespace {

// A device that meets every need: Vulkan 1.3, the features, the swapchain, a graphics queue that
// presents.
vk::DeviceDescription usable(const std::string& name, VkPhysicalDeviceType type) {
    vk::DeviceDescription device;
    device.name = name;
    device.type = type;
    device.api_version = VK_API_VERSION_1_3;
    device.dynamic_rendering = true;
    device.synchronization2 = true;
    device.swapchain = true;
    device.queue_families = {{true, true}};
    return device;
}

const vk::DeviceNeeds HEADLESS{false, false};
const vk::DeviceNeeds WINDOWED{true, true};

TEST(DeviceChoice, PrefersDiscreteOverIntegratedOverVirtualOverCpu) {
    std::vector<vk::DeviceDescription> devices = {
        usable("llvmpipe", VK_PHYSICAL_DEVICE_TYPE_CPU),
        usable("virtio", VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU),
        usable("Intel UHD", VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU),
        usable("Radeon RX", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU),
    };
    // Removing the winner each time walks down the whole ranking.
    for (size_t expected : {3u, 2u, 1u, 0u}) {
        vk::DeviceChoice choice = vk::choose_device(devices, HEADLESS, "");
        ASSERT_EQ(choice.error, "");
        EXPECT_EQ(choice.index, expected);
        devices.resize(expected);
    }
    vk::DeviceChoice choice =
        vk::choose_device({usable("Radeon RX", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU)}, HEADLESS, "");
    EXPECT_EQ(choice.why, "preferred type discrete GPU (discrete > integrated > virtual > CPU)");
}

TEST(DeviceChoice, OfEqualTypesTheFirstWins) {
    vk::DeviceChoice choice = vk::choose_device({usable("GPU A", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU),
                                                 usable("GPU B", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU)},
                                                HEADLESS, "");
    EXPECT_EQ(choice.index, 0u);
}

TEST(DeviceChoice, AnUnusableDiscreteGpuLosesToAUsableCpu) {
    vk::DeviceDescription old_gpu = usable("Old GPU", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU);
    old_gpu.api_version = VK_API_VERSION_1_2;
    vk::DeviceChoice choice =
        vk::choose_device({old_gpu, usable("llvmpipe", VK_PHYSICAL_DEVICE_TYPE_CPU)}, HEADLESS, "");
    ASSERT_EQ(choice.error, "");
    EXPECT_EQ(choice.index, 1u);
    EXPECT_EQ(choice.why, "preferred type CPU (discrete > integrated > virtual > CPU)");
    EXPECT_EQ(choice.listing, "  [0] Old GPU (discrete GPU): unusable, supports only Vulkan 1.2\n"
                              "  [1] llvmpipe (CPU)\n");
}

TEST(DeviceChoice, EachReasonForAnUnusableDeviceIsListed) {
    vk::DeviceDescription old_gpu = usable("Old GPU", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU);
    old_gpu.api_version = VK_MAKE_API_VERSION(0, 1, 2, 198);
    vk::DeviceDescription no_sync2 = usable("No sync2", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU);
    no_sync2.synchronization2 = false;
    vk::DeviceDescription no_swapchain = usable("Compute card", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU);
    no_swapchain.swapchain = false;
    vk::DeviceDescription no_present = usable("Headless GPU", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU);
    no_present.queue_families = {{true, false}, {false, true}}; // graphics and present, never together
    vk::DeviceDescription no_graphics = usable("Compute only", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU);
    no_graphics.queue_families = {{false, true}};

    vk::DeviceChoice choice = vk::choose_device({old_gpu, no_sync2, no_swapchain, no_present, no_graphics,
                                                 usable("llvmpipe", VK_PHYSICAL_DEVICE_TYPE_CPU)},
                                                WINDOWED, "");
    ASSERT_EQ(choice.error, "");
    EXPECT_EQ(choice.index, 5u);
    EXPECT_EQ(
        choice.listing,
        "  [0] Old GPU (discrete GPU): unusable, supports only Vulkan 1.2\n"
        "  [1] No sync2 (discrete GPU): unusable, lacks dynamic rendering or synchronization2\n"
        "  [2] Compute card (discrete GPU): unusable, has no VK_KHR_swapchain\n"
        "  [3] Headless GPU (discrete GPU): unusable, has no graphics queue that can present to the window\n"
        "  [4] Compute only (discrete GPU): unusable, has no graphics queue\n"
        "  [5] llvmpipe (CPU)\n");
}

TEST(DeviceChoice, WithoutAWindowNeitherSwapchainNorPresentationMatters) {
    vk::DeviceDescription gpu = usable("Compute card", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU);
    gpu.swapchain = false;
    gpu.queue_families = {{false, false}, {true, false}};
    vk::DeviceChoice choice = vk::choose_device({gpu}, HEADLESS, "");
    ASSERT_EQ(choice.error, "");
    EXPECT_EQ(choice.queue_family, 1u);
}

TEST(DeviceChoice, TheQueueFamilyIsTheFirstGraphicsFamilyThatPresents) {
    vk::DeviceDescription gpu = usable("GPU", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU);
    gpu.queue_families = {{false, true}, {true, false}, {true, true}, {true, true}};
    EXPECT_EQ(vk::choose_device({gpu}, WINDOWED, "").queue_family, 2u);
}

TEST(DeviceChoice, SelectorByIndexOverridesTheRanking) {
    vk::DeviceChoice choice = vk::choose_device({usable("Radeon RX", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU),
                                                 usable("llvmpipe", VK_PHYSICAL_DEVICE_TYPE_CPU)},
                                                HEADLESS, "1");
    ASSERT_EQ(choice.error, "");
    EXPECT_EQ(choice.index, 1u);
    EXPECT_EQ(choice.why, "selected by --device 1");
}

TEST(DeviceChoice, SelectorIsACaseInsensitiveSubstringOfTheName) {
    vk::DeviceChoice choice =
        vk::choose_device({usable("Radeon RX 7900", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU),
                           usable("llvmpipe (LLVM 15.0.6, 256 bits)", VK_PHYSICAL_DEVICE_TYPE_CPU)},
                          HEADLESS, "LLVMPipe");
    ASSERT_EQ(choice.error, "");
    EXPECT_EQ(choice.index, 1u);
    EXPECT_EQ(choice.why, "selected by --device LLVMPipe");
}

TEST(DeviceChoice, ASelectorThatMatchesNothingListsTheDevices) {
    vk::DeviceDescription old_gpu = usable("Old GPU", VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU);
    old_gpu.api_version = VK_API_VERSION_1_1;
    vk::DeviceChoice choice =
        vk::choose_device({old_gpu, usable("llvmpipe", VK_PHYSICAL_DEVICE_TYPE_CPU)}, HEADLESS, "nvidia");
    EXPECT_EQ(choice.error, "--device nvidia: no usable device matches; devices:\n"
                            "  [0] Old GPU (integrated GPU): unusable, supports only Vulkan 1.1\n"
                            "  [1] llvmpipe (CPU)\n");
    // An index past the end matches nothing either.
    EXPECT_NE(vk::choose_device({old_gpu}, HEADLESS, "2").error, "");
}

TEST(DeviceChoice, ASelectorThatMatchesOnlyUnusableDevicesFails) {
    vk::DeviceDescription old_gpu = usable("Old GPU", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU);
    old_gpu.api_version = VK_API_VERSION_1_2;
    std::vector<vk::DeviceDescription> devices = {old_gpu, usable("llvmpipe", VK_PHYSICAL_DEVICE_TYPE_CPU)};
    for (const char* selector : {"old", "0"}) {
        vk::DeviceChoice choice = vk::choose_device(devices, HEADLESS, selector);
        EXPECT_EQ(choice.error, std::string("--device ") + selector +
                                    ": no usable device matches; devices:\n"
                                    "  [0] Old GPU (discrete GPU): unusable, supports only Vulkan 1.2\n"
                                    "  [1] llvmpipe (CPU)\n");
    }
}

TEST(DeviceChoice, NoUsableDeviceSaysWhatToInstall) {
    vk::DeviceDescription old_gpu = usable("Old GPU", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU);
    old_gpu.api_version = VK_API_VERSION_1_2;
    vk::DeviceChoice choice = vk::choose_device({old_gpu}, HEADLESS, "");
    EXPECT_EQ(choice.error,
              std::string("no usable Vulkan 1.3 device; ") + vk::NO_DEVICE_HINT +
                  "; devices:\n  [0] Old GPU (discrete GPU): unusable, supports only Vulkan 1.2\n");
}

} // namespace
