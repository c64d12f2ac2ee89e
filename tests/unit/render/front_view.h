// The fixtures of the offscreen tests that find a model's pixels (animated, morphed and skinned
// models): the model drawn at 320x180 from tests/data/animation/front.json's fixed camera at
// (0, 0, 4) on a black background, under the validation layer, whose messages fail the test; and
// where a world-space point lands in the image.
#pragma once
#include <atomic>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "offscreen_frames.h"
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

    // `model` (under tests/data) drawn with `debug`, its animations as `animation` selects them.
    void open(const std::string& model, scene::DebugView debug, const std::string& animation = {}) {
        scene_ = test::load_scene(DATA + "animation/front.json", DATA + model, animation);
        debug_ = debug;
        frames_ = std::make_unique<OffscreenFrames>(scene_, debug, VkExtent2D{WIDTH, HEIGHT}, messages_);
    }
    void TearDown() override {
        frames_.reset();
        EXPECT_EQ(messages_.load(), 0u) << "the validation layer reported messages (see stderr)";
    }

    image::Rgba8Image drawn_at(double seconds) { return frames_->draw(scene_.config, debug_, seconds); }

    // Where a world-space point lands in the image (Vulkan's clip space: y down).
    Pixel projected(glm::vec3 world) const {
        scene::FrameState frame =
            scene::evaluate_frame(scene_.config, 0.0f, float(WIDTH) / float(HEIGHT), debug_);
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

    std::atomic<uint32_t> messages_{0}; // outlives the frames: the layer reports until the end
    test::Scene scene_;                 // the frames keep a reference to its model
    scene::DebugView debug_ = scene::DebugView::None;
    std::unique_ptr<OffscreenFrames> frames_;
};

// The quads of tests/data/animation (made by make_animation_cases.py, white in the diffuse view,
// whatever the lights) and where they are at each tested time.
class AnimatedQuad : public FrontView {
protected:
    void open(const std::string& model, const std::string& animation = {}) {
        FrontView::open("animation/" + model, scene::DebugView::Diffuse, animation);
    }

    // The quad's pixels at `seconds` are centred on `world`.
    void expect_quad_at(double seconds, glm::vec3 world) {
        expect_pixels_centred_at(
            drawn_at(seconds), [](const uint8_t* p) { return p[0] > 128; }, world,
            "the quad at t = " + std::to_string(seconds));
    }
};

} // namespace test
