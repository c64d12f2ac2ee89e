// vk::GpuTimer: GPU time of recorded work from a pair of timestamp queries per slot (a frame in
// flight), on queues that have timestamps.
#pragma once
#include <cstdint>
#include <optional>

#include "vk/context.h"
#include "vk/owned.h"

namespace vk {

class GpuTimer {
public:
    // No queries, and every reading empty, when the context's queue has no timestamps.
    GpuTimer(const Context& context, uint32_t slots);
    GpuTimer(const GpuTimer&) = delete;
    GpuTimer& operator=(const GpuTimer&) = delete;

    // Around the commands to time, in one command buffer. `stage` is the first timestamp's:
    // TOP_OF_PIPE at the start of a frame; ALL_COMMANDS after other work, so the reading is the
    // timed commands' alone (lavapipe writes a TOP_OF_PIPE timestamp without waiting for the work
    // before it, which a timing of a frame's last pass would then include).
    void begin(VkCommandBuffer cmd, uint32_t slot,
               VkPipelineStageFlags2 stage = VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT) const;
    void end(VkCommandBuffer cmd, uint32_t slot) const;
    // Milliseconds between the slot's begin and end; call once its commands have completed.
    std::optional<double> ms(uint32_t slot) const;

private:
    const Context& context_;
    OwnedQueryPool pool_;
};

} // namespace vk
