// The fixture of the headless tests that find a model's pixels (test_animation_render.cpp,
// test_skin_render.cpp): the model drawn at 320x180 from tests/data/animation/front.json's fixed
// camera at (0, 0, 4) on a black background, under the validation layer, whose messages fail the
// test; and where a world-space point lands in the image.
#pragma once
#include <atomic>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "app/headless.h"
#include "scene/eval/frame_state.h"

namespace test {

class FrontView : public testing::Test {
protected:
    static constexpr uint32_t WIDTH = 320;
    static constexpr uint32_t HEIGHT = 180;
    inline static const std::string DATA = std::string(VKPHONG_SOURCE_DIR) + "/tests/data/";

    struct Pixel {
        double x = 0, y = 0;
    };

    // `options` names the model (under tests/data) and any debug view or animation.
    void open(app::SceneOptions options) {
        options.model = DATA + options.model;
        options.scene_file = DATA + "animation/front.json";
        options.size = std::to_string(WIDTH) + "x" + std::to_string(HEIGHT);
        scene_ = app::load_scene(options);
        vk::ContextOptions context = app::context_options(options);
        context.validation_messages = &messages_;
        session_ = std::make_unique<app::HeadlessSession>(scene_, context);
    }
    void TearDown() override {
        session_.reset();
        EXPECT_EQ(messages_.load(), 0u) << "the validation layer reported messages (see stderr)";
    }

    image::Rgba8Image drawn_at(double seconds) {
        session_->draw(seconds, true);
        image::Rgba8Image image;
        session_->read_pixels(image);
        return image;
    }

    // Where a world-space point lands in the image (Vulkan's clip space: y down).
    Pixel projected(glm::vec3 world) const {
        scene::FrameState frame =
            scene::evaluate_frame(scene_.config, 0.0f, float(WIDTH) / float(HEIGHT), scene_.debug);
        glm::vec4 clip = frame.camera.projection * frame.camera.view * glm::vec4(world, 1.0f);
        return {(clip.x / clip.w * 0.5 + 0.5) * WIDTH, (clip.y / clip.w * 0.5 + 0.5) * HEIGHT};
    }

    // The centre of the pixels whose RGBA bytes `selected` accepts (pixel centres at +0.5) is
    // within 1 px of where `world` lands, and there are at least 50 of them.
    template <class Select>
    void expect_pixels_centred_at(const image::Rgba8Image& image, Select selected, glm::vec3 world,
                                  const std::string& what) {
        double x = 0, y = 0;
        size_t pixels = 0;
        for (uint32_t py = 0; py < image.height; ++py) {
            for (uint32_t px = 0; px < image.width; ++px) {
                if (selected(&image.pixels[(size_t(py) * image.width + px) * 4])) {
                    x += px + 0.5;
                    y += py + 0.5;
                    ++pixels;
                }
            }
        }
        ASSERT_GE(pixels, 50u) << what << ": not in the image";
        Pixel expected = projected(world);
        EXPECT_NEAR(x / double(pixels), expected.x, 1.0) << what;
        EXPECT_NEAR(y / double(pixels), expected.y, 1.0) << what;
    }

    std::atomic<uint32_t> messages_{0};
    app::LoadedScene scene_;
    std::unique_ptr<app::HeadlessSession> session_;
};

} // namespace test
