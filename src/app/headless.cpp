#include "app/headless.h"


#include "base/stopwatch.h"
#include "vk/check.h"

namespace app {

HeadlessSession::HeadlessSession(LoadedScene& scene, const vk::ContextOptions& options)
    : HeadlessSession(scene, std::make_unique<vk::Context>(options)) {}

HeadlessSession::HeadlessSession(LoadedScene& scene, std::unique_ptr<vk::Context> context)
    : scene_(&scene), owned_context_(std::move(context)), context_(*owned_context_), cache_(context_),
      renderer_(context_, cache_, render::OffscreenTarget::COLOR_FORMAT, sample_count(context_, scene.samples, 1)),
      gpu_model_(std::in_place, context_, scene.model, renderer_.material_layout(), scene.config.shininess,
                 &timings_.upload),
      target_(std::in_place, context_, scene.size, renderer_.samples()), timer_(context_, 1),
      animator_(std::in_place, scene.model.rig, scene.animations) {
    set_model_pipelines();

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

void HeadlessSession::set_model_pipelines() {
    base::Stopwatch watch;
    renderer_.set_model(scene_->model, *gpu_model_, scene_->expected_features());
    timings_.pipelines_ms = watch.ms();
}

void HeadlessSession::set_scene(LoadedScene& scene, bool keep_model) {
    scene_ = &scene;
    if (!keep_model) {
        gpu_model_.reset(); // before the upload: memory stays bounded by the larger model
        timings_.upload = {};
        gpu_model_.emplace(context_, scene.model, renderer_.material_layout(), scene.config.shininess,
                           &timings_.upload);
    }
    if (target_->extent().width != scene.size.width || target_->extent().height != scene.size.height) {
        target_.reset();
        target_.emplace(context_, scene.size, renderer_.samples());
    }
    animator_.emplace(scene.model.rig, scene.animations); // a kept model has moved into `scene`
    set_model_pipelines();
}

HeadlessSession::~HeadlessSession() {
    vkDeviceWaitIdle(context_.device()); // a failed frame may still be in flight
}

render::DrawStats HeadlessSession::draw(double seconds, bool read_back) {
    VkExtent2D extent = target_->extent();
    scene::FrameState state = scene::evaluate_frame(scene_->config, static_cast<float>(seconds),
                                                    float(extent.width) / float(extent.height), scene_->debug);
    base::Stopwatch watch;
    state.pose = animator_->at(seconds);
    timings_.animation_ms = watch.ms();
    VkCommandBuffer cmd = renderer_.begin_frame(0);
    timer_.begin(cmd, 0);
    if (statistics_) {
        vkCmdResetQueryPool(cmd, statistics_.get(), 0, 1);
        vkCmdBeginQuery(cmd, statistics_.get(), 0, 0);
    }
    render::DrawStats stats = renderer_.record(cmd, 0, target_->target(), state, scene_->config.light_cubes);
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

void HeadlessSession::read_pixels(image::Rgba8Image& image) const {
    image.width = target_->extent().width;
    image.height = target_->extent().height;
    target_->read_pixels(image.pixels);
}

std::optional<double> HeadlessSession::last_gpu_ms() const {
    return timer_.ms(0);
}

std::optional<HeadlessSession::Statistics> HeadlessSession::last_statistics() const {
    if (!statistics_)
        return std::nullopt;
    uint64_t values[2] = {}; // in bit order: clipping primitives, then fragment shader invocations
    if (vkGetQueryPoolResults(context_.device(), statistics_.get(), 0, 1, sizeof(values), values, sizeof(values),
                              VK_QUERY_RESULT_64_BIT) != VK_SUCCESS)
        return std::nullopt;
    return Statistics{values[0], values[1]};
}

} // namespace app
