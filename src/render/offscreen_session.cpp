#include "render/offscreen_session.h"

#include "base/stopwatch.h"
#include "vk/check.h"

namespace render {

OffscreenSession::OffscreenSession(vk::Context& context, VkSampleCountFlagBits samples,
                                   const OffscreenModel& model, VkExtent2D size)
    : context_(context), cache_(context_),
      renderer_(context_, cache_, OffscreenTarget::COLOR_FORMAT, samples),
      gpu_model_(std::in_place, context_, model.model, renderer_.material_layout(), model.shininess,
                 &timings_.upload),
      target_(std::in_place, context_, size, renderer_.samples()), timer_(context_, 1),
      animator_(std::in_place, model.model.rig, model.animations) {
    set_pipelines(model);

    if (context_.pipeline_statistics) {
        VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
        info.queryType = VK_QUERY_TYPE_PIPELINE_STATISTICS;
        info.queryCount = 1;
        info.pipelineStatistics = VK_QUERY_PIPELINE_STATISTIC_CLIPPING_PRIMITIVES_BIT |
                                  VK_QUERY_PIPELINE_STATISTIC_FRAGMENT_SHADER_INVOCATIONS_BIT;
        VkQueryPool pool = VK_NULL_HANDLE;
        VK_CHECK(vkCreateQueryPool(context_.device(), &info, nullptr, &pool));
        statistics_ = {context_.device(), pool};
    }
}

void OffscreenSession::set_pipelines(const OffscreenModel& model) {
    base::Stopwatch watch;
    renderer_.set_model(model.model, *gpu_model_, model.features);
    timings_.pipelines_ms = watch.ms();
}

void OffscreenSession::set_model(const OffscreenModel& model, VkExtent2D size, bool keep_upload) {
    if (!keep_upload) {
        gpu_model_.reset(); // before the upload: memory stays bounded by the larger model
        timings_.upload = {};
        gpu_model_.emplace(context_, model.model, renderer_.material_layout(), model.shininess,
                           &timings_.upload);
    }
    if (target_->extent().width != size.width || target_->extent().height != size.height) {
        target_.reset();
        target_.emplace(context_, size, renderer_.samples());
    }
    animator_.emplace(model.model.rig, model.animations); // a kept model has moved: its rig with it
    set_pipelines(model);
}

OffscreenSession::~OffscreenSession() {
    vkDeviceWaitIdle(context_.device()); // a failed frame may still be in flight
}

DrawStats OffscreenSession::draw(const scene::SceneConfig& config, scene::DebugView debug, double seconds,
                                 bool read_back) {
    VkExtent2D extent = target_->extent();
    scene::FrameState state = scene::evaluate_frame(config, static_cast<float>(seconds),
                                                    float(extent.width) / float(extent.height), debug);
    base::Stopwatch watch;
    state.pose = animator_->at(seconds);
    timings_.animation_ms = watch.ms();
    VkCommandBuffer cmd = renderer_.begin_frame(0);
    timer_.begin(cmd, 0);
    if (statistics_) {
        vkCmdResetQueryPool(cmd, statistics_.get(), 0, 1);
        vkCmdBeginQuery(cmd, statistics_.get(), 0, 0);
    }
    DrawStats stats = renderer_.record(cmd, 0, target_->target(), state, config.light_cubes);
    timings_.morph_ms = renderer_.morph_blend_ms();
    if (statistics_)
        vkCmdEndQuery(cmd, statistics_.get(), 0);
    if (read_back)
        target_->record_readback(cmd);
    timer_.end(cmd, 0);
    renderer_.submit(0);
    renderer_.wait_idle();
    return stats;
}

std::optional<double> OffscreenSession::last_gpu_ms() const {
    return timer_.ms(0);
}

std::optional<OffscreenSession::Statistics> OffscreenSession::last_statistics() const {
    if (!statistics_)
        return std::nullopt;
    uint64_t values[2] = {}; // in bit order: clipping primitives, then fragment shader invocations
    if (vkGetQueryPoolResults(context_.device(), statistics_.get(), 0, 1, sizeof(values), values,
                              sizeof(values), VK_QUERY_RESULT_64_BIT) != VK_SUCCESS)
        return std::nullopt;
    return Statistics{values[0], values[1]};
}

} // namespace render
