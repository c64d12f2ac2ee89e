#include "app/headless.h"

namespace app {
namespace {

render::OffscreenModel offscreen_model(LoadedScene& scene) {
    return {scene.model, scene.config.shininess, scene.animations, scene.expected_features()};
}

} // namespace

HeadlessSession::HeadlessSession(LoadedScene& scene, const vk::ContextOptions& options)
    : HeadlessSession(scene, std::make_unique<vk::Context>(options)) {}

HeadlessSession::HeadlessSession(LoadedScene& scene, std::unique_ptr<vk::Context> context)
    : scene_(&scene), context_(std::move(context)),
      offscreen_(*context_, sample_count(*context_, scene.samples, 1), offscreen_model(scene), scene.size) {
    load_environment(scene);
}

void HeadlessSession::set_scene(LoadedScene& scene, bool keep_model) {
    scene_ = &scene;
    offscreen_.set_model(offscreen_model(scene), scene.size, keep_model);
    load_environment(scene);
}

void HeadlessSession::load_environment(const LoadedScene& scene) {
    const image::HdrImage& environment = scene.environment;
    if (!environment.empty())
        environment_ms_ = offscreen_.load_environment(environment.width, environment.height, environment.rgba);
}

void HeadlessSession::read_pixels(image::Rgba8Image& image) const {
    image.width = offscreen_.extent().width;
    image.height = offscreen_.extent().height;
    offscreen_.read_pixels(image.pixels);
}

} // namespace app
