#include "offscreen_frames.h"

#include "scene/animation.h"
#include "scene/import/model_loader.h"

namespace test {
namespace {

const std::filesystem::path BUILT_IN = std::filesystem::path(VKPHONG_SOURCE_DIR) / "assets/default_scene";

vk::ContextOptions validated(std::atomic<uint32_t>& messages) {
    vk::ContextOptions options;
    options.validation = true; // these tests exist to run clean under the layer, whatever the environment
    options.validation_messages = &messages;
    return options;
}

} // namespace

Scene load_scene(const std::filesystem::path& scene_file, const std::filesystem::path& model,
                 const std::string& animation) {
    Scene loaded;
    loaded.config =
        scene::parse_scene_file(scene_file.empty() ? BUILT_IN / "default_scene.json" : scene_file);
    const std::filesystem::path model_file = model.empty() ? loaded.config.model : model;
    loaded.model = scene::load_model(model_file.empty() ? BUILT_IN / "default_scene.gltf" : model_file, {});
    loaded.animations = scene::select_animations(loaded.model.rig, animation);
    const scene::Bounds framed = scene::animated_bounds(loaded.model, loaded.animations);
    scene::fit_to_model(loaded.config, loaded.model, &framed);
    return loaded;
}

OffscreenFrames::OffscreenFrames(Scene& scene, scene::DebugView debug, VkExtent2D size,
                                 std::atomic<uint32_t>& messages, VkSampleCountFlagBits samples)
    : context_(validated(messages)),
      session_(context_, samples,
               {scene.model, scene.config.shininess, scene.animations,
                scene::evaluate_frame(scene.config, 0.0f, 1.0f, debug).features},
               size) {}

image::Rgba8Image OffscreenFrames::draw(const scene::SceneConfig& config, scene::DebugView debug,
                                        double seconds) {
    session_.draw(config, debug, seconds, true);
    image::Rgba8Image image{session_.extent().width, session_.extent().height, {}};
    session_.read_pixels(image.pixels);
    return image;
}

} // namespace test
