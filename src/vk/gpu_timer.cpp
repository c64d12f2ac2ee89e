#include "vk/gpu_timer.h"

#include <vector>

#include "vk/check.h"

namespace vk {

GpuTimer::GpuTimer(const Context& context, uint32_t slots) : context_(context) {
    uint32_t family_count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(context.physical_device(), &family_count, nullptr);
    std::vector<VkQueueFamilyProperties> families(family_count);
    vkGetPhysicalDeviceQueueFamilyProperties(context.physical_device(), &family_count, families.data());
    if (families[context.queue_family()].timestampValidBits == 0)
        return;
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = 2 * slots;
    VkQueryPool pool = VK_NULL_HANDLE;
    VK_CHECK(vkCreateQueryPool(context.device(), &info, nullptr, &pool));
    pool_ = {context.device(), pool};
}

void GpuTimer::begin(VkCommandBuffer cmd, uint32_t slot, VkPipelineStageFlags2 stage) const {
    if (!pool_)
        return;
    vkCmdResetQueryPool(cmd, pool_.get(), 2 * slot, 2);
    vkCmdWriteTimestamp2(cmd, stage, pool_.get(), 2 * slot);
}

void GpuTimer::end(VkCommandBuffer cmd, uint32_t slot) const {
    if (pool_)
        vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, pool_.get(), 2 * slot + 1);
}

std::optional<double> GpuTimer::ms(uint32_t slot) const {
    if (!pool_)
        return std::nullopt;
    uint64_t ticks[2] = {};
    if (vkGetQueryPoolResults(context_.device(), pool_.get(), 2 * slot, 2, sizeof(ticks), ticks, sizeof(uint64_t),
                              VK_QUERY_RESULT_64_BIT) != VK_SUCCESS)
        return std::nullopt;
    return double(ticks[1] - ticks[0]) * context_.properties.limits.timestampPeriod * 1e-6;
}

} // namespace vk
