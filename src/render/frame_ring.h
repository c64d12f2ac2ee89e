// The frames in flight: per slot a command buffer and the fence its submission signals, so that
// the CPU records slot i + 1 while the GPU still draws slot i.
#pragma once
#include <array>
#include <cstdint>

#include "interface.h"
#include "vk/context.h"
#include "vk/owned.h"

namespace render {

class FrameRing {
public:
    explicit FrameRing(const vk::Context& context);
    ~FrameRing(); // waits for the device: a pending command buffer must not be freed
    FrameRing(const FrameRing&) = delete;
    FrameRing& operator=(const FrameRing&) = delete;

    // Waits until the slot's last submission has finished, then begins its command buffer.
    VkCommandBuffer begin(uint32_t slot);
    // Ends and submits the slot's command buffer; the semaphores are optional (the viewer's).
    void submit(uint32_t slot, VkSemaphore wait = VK_NULL_HANDLE, VkSemaphore signal = VK_NULL_HANDLE);
    // Waits for every submitted slot.
    void wait_idle();

private:
    struct Slot {
        VkCommandBuffer cmd = VK_NULL_HANDLE; // freed with the pool
        vk::OwnedFence fence;
        bool in_flight = false; // submitted and not yet waited for: only then is the fence waited on
    };
    void wait(Slot& slot);

    const vk::Context& context_;
    vk::OwnedCommandPool pool_;
    std::array<Slot, gpu::FRAMES_IN_FLIGHT> slots_;
};

} // namespace render
