#include "app/headless.h"

#include <chrono>

namespace app {
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

HeadlessSession::HeadlessSession(const LoadedScene& scene, const vk::ContextOptions& options)
    : scene_(scene), context_(options), cache_(context_),
      renderer_(context_, cache_, render::OffscreenTarget::COLOR_FORMAT),
      gpu_model_(context_, scene.model, renderer_.material_layout(), scene.config.shininess, &timings_.upload),
      target_(context_, scene.size) {
    auto start = std::chrono::steady_clock::now();
    renderer_.set_model(scene_.model, gpu_model_);
    timings_.pipelines_ms = ms_since(start);
}

render::DrawStats HeadlessSession::render_frame(double seconds, image::Rgba8Image& image) {
    VkExtent2D extent = target_.extent();
    scene::FrameState state = scene::evaluate_frame(scene_.config, static_cast<float>(seconds),
                                                    float(extent.width) / float(extent.height), scene_.debug);
    VkCommandBuffer cmd = renderer_.begin_frame(0);
    render::DrawStats stats = renderer_.record(cmd, 0, target_.target(), state, scene_.config.light_cubes);
    target_.record_readback(cmd);
    renderer_.submit(0);
    renderer_.wait_idle();
    image.width = extent.width;
    image.height = extent.height;
    target_.read_pixels(image.pixels);
    return stats;
}

} // namespace app
