// Graphics pipelines for dynamic rendering, and the on-disk pipeline cache.
#pragma once
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

#include "vk/context.h"
#include "vk/owned.h"

namespace vk {

// A VkPipelineCache loaded from and saved to $XDG_CACHE_HOME/vkphong (else ~/.cache/vkphong),
// one file per device and driver: lavapipe compiles every pipeline with LLVM, so a warm cache
// saves most of the start-up time. A missing or stale file simply starts empty.
class PipelineCache {
public:
    // `persistent` false: an in-memory cache that neither loads nor saves (bench's cold runs).
    explicit PipelineCache(const Context& context, bool persistent = true);
    ~PipelineCache(); // saves
    PipelineCache(const PipelineCache&) = delete;
    PipelineCache& operator=(const PipelineCache&) = delete;
    VkPipelineCache handle() const { return cache_.get(); }
    bool loaded_from_disk() const { return loaded_; }

private:
    VkDevice device_;
    OwnedPipelineCache cache_;
    std::filesystem::path file_;
    bool loaded_ = false;
};

struct SpecializationValue {
    uint32_t id;
    uint32_t value;
};

struct GraphicsPipelineDesc {
    std::span<const uint32_t> vertex_spirv;
    std::span<const uint32_t> fragment_spirv;
    std::vector<SpecializationValue> constants; // for both stages
    std::vector<VkVertexInputBindingDescription> vertex_bindings;
    std::vector<VkVertexInputAttributeDescription> vertex_attributes;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkFormat color_format = VK_FORMAT_UNDEFINED; // UNDEFINED: depth only (a shadow map)
    VkFormat depth_format = VK_FORMAT_UNDEFINED;
    bool depth_bias = false;  // the depth bias is dynamic state (vkCmdSetDepthBias)
    bool depth_test = true;   // off: drawn over whatever depth is there (the viewer's panel)
    bool depth_write = true;
    bool alpha_blend = false; // premultiplied-free "over": src alpha, one minus src alpha
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT; // the target's (MSAA)
    // Cull mode and front face are dynamic state (per draw: double-sided and mirrored nodes);
    // viewport and scissor are dynamic so one pipeline serves every target size.
};

OwnedPipeline create_graphics_pipeline(const Context& context, VkPipelineCache cache,
                                       const GraphicsPipelineDesc& desc);

// A pipeline layout of `sets` (in set order) and one push-constant range.
OwnedPipelineLayout create_pipeline_layout(VkDevice device, std::initializer_list<VkDescriptorSetLayout> sets,
                                           VkPushConstantRange push);

OwnedPipeline create_compute_pipeline(const Context& context, VkPipelineCache cache, VkPipelineLayout layout,
                                      std::span<const uint32_t> spirv);

} // namespace vk
