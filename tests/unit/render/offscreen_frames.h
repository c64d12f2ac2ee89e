// What the rendering tests draw with: a model in a scene file, fitted to each other as the front
// ends fit them, and a render::OffscreenSession on a device of its own under the validation layer,
// whose frames come back as images.
#pragma once
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "image/image_file.h"
#include "render/offscreen_session.h"
#include "scene/config/scene_config.h"
#include "scene/eval/frame_state.h"
#include "scene/model.h"
#include "vk/context.h"

namespace test {

struct Scene {
    scene::Model model;
    scene::SceneConfig config;
    std::vector<uint32_t> animations; // the model's animations that play
};

// `scene_file` (empty: the built-in scene's) with `model` (empty: the one the scene file names,
// else the built-in scene's) and the animations `animation` selects as --animation does (empty:
// the first), the scene fitted to the model's animated bounds.
Scene load_scene(const std::filesystem::path& scene_file, const std::filesystem::path& model = {},
                 const std::string& animation = {});

class OffscreenFrames {
public:
    // Uploads `scene`'s model (kept by reference) and makes its pipelines for `debug`. The
    // validation layer's messages are counted in `messages`, which must outlive this: the layer
    // reports until the instance is destroyed.
    OffscreenFrames(Scene& scene, scene::DebugView debug, VkExtent2D size, std::atomic<uint32_t>& messages,
                    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);

    // Draws `config` at `seconds` and reads the frame back.
    image::Rgba8Image draw(const scene::SceneConfig& config, scene::DebugView debug, double seconds);
    const render::OffscreenSession& session() const { return session_; }
    render::OffscreenSession& session() { return session_; }

private:
    vk::Context context_;
    render::OffscreenSession session_; // after the context: it draws on it
};

} // namespace test
