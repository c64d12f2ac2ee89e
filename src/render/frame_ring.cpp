#include "render/frame_ring.h"

#include "base/stop_signal.h"
#include "vk/check.h"

namespace render {

FrameRing::FrameRing(const vk::Context& context)
    : context_(context), pool_(vk::create_command_pool(context.device(), context.queue_family(),
                                                       VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT)) {
    for (Slot& slot : slots_) {
        VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        alloc.commandPool = pool_.get();
        alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        alloc.commandBufferCount = 1;
        VK_CHECK(vkAllocateCommandBuffers(context.device(), &alloc, &slot.cmd));
        slot.fence = vk::create_fence(context.device());
    }
}

FrameRing::~FrameRing() {
    vkDeviceWaitIdle(context_.device());
}

void FrameRing::wait(Slot& slot) {
    if (!slot.in_flight)
        return;
    VkFence fence = slot.fence.get();
    // In slices, so that a stop need not wait for a frame that takes minutes. Only the first slice
    // goes through VK_CALL: fault injection counts calls, and the number of slices is a matter of time.
    constexpr uint64_t SLICE_NS = 50'000'000;
    VkResult result = VK_CALL(vkWaitForFences(context_.device(), 1, &fence, VK_TRUE, SLICE_NS));
    while (result == VK_TIMEOUT) {
        base::end_if_stop_overdue();
        result = vkWaitForFences(context_.device(), 1, &fence, VK_TRUE, SLICE_NS);
    }
    VK_CHECK_RESULT(result, "vkWaitForFences");
    VK_CHECK(vkResetFences(context_.device(), 1, &fence));
    slot.in_flight = false;
}

VkCommandBuffer FrameRing::begin(uint32_t slot_index) {
    Slot& slot = slots_[slot_index];
    wait(slot);
    VK_CHECK(vkResetCommandBuffer(slot.cmd, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(slot.cmd, &begin));
    return slot.cmd;
}

void FrameRing::submit(uint32_t slot_index, VkSemaphore wait, VkSemaphore signal) {
    Slot& slot = slots_[slot_index];
    VK_CHECK(vkEndCommandBuffer(slot.cmd));
    VkCommandBufferSubmitInfo cmd_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmd_info.commandBuffer = slot.cmd;
    VkSemaphoreSubmitInfo wait_info{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    wait_info.semaphore = wait;
    wait_info.stageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    VkSemaphoreSubmitInfo signal_info{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    signal_info.semaphore = signal;
    signal_info.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.waitSemaphoreInfoCount = wait ? 1 : 0;
    submit.pWaitSemaphoreInfos = &wait_info;
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmd_info;
    submit.signalSemaphoreInfoCount = signal ? 1 : 0;
    submit.pSignalSemaphoreInfos = &signal_info;
    VK_CHECK(vkQueueSubmit2(context_.queue(), 1, &submit, slot.fence.get()));
    slot.in_flight = true;
}

void FrameRing::wait_idle() {
    for (Slot& slot : slots_)
        wait(slot);
}

} // namespace render
