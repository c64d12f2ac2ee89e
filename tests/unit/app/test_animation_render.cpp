// Animated models drawn headless: at each tested time the quad of tests/data/animation (made by
// make_animation_cases.py) is where the interpolated transform puts it, its pixel centroid within
// 1 px of the projected position worked out by hand.
#include <atomic>
#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "app/headless.h"
#include "scene/frame_state.h"

namespace {

constexpr uint32_t WIDTH = 320;
constexpr uint32_t HEIGHT = 180;
const std::string DATA = std::string(VKPHONG_SOURCE_DIR) + "/tests/data/animation/";

struct Centroid {
    double x = 0, y = 0;
    size_t pixels = 0;
};

class AnimatedQuad : public testing::Test {
protected:
    void open(const std::string& model, const std::string& animation = "") {
        app::SceneOptions options;
        options.model = DATA + model;
        options.scene_file = DATA + "front.json"; // fixed camera at (0, 0, 4), black background
        options.size = std::to_string(WIDTH) + "x" + std::to_string(HEIGHT);
        options.debug = "diffuse"; // the white quad, whatever the lights
        options.animation = animation;
        scene_ = app::load_scene(options);
        vk::ContextOptions context = app::context_options(options);
        context.validation_messages = &messages_;
        session_ = std::make_unique<app::HeadlessSession>(scene_, context);
    }
    void TearDown() override {
        session_.reset();
        EXPECT_EQ(messages_.load(), 0u) << "the validation layer reported messages (see stderr)";
    }

    // The centre of the quad's pixels at `seconds` (pixel centres at +0.5).
    Centroid drawn_at(double seconds) {
        session_->draw(seconds, true);
        image::Rgba8Image image;
        session_->read_pixels(image);
        Centroid c;
        for (uint32_t y = 0; y < image.height; ++y) {
            for (uint32_t x = 0; x < image.width; ++x) {
                if (image.pixels[(size_t(y) * image.width + x) * 4] > 128) {
                    c.x += x + 0.5;
                    c.y += y + 0.5;
                    ++c.pixels;
                }
            }
        }
        if (c.pixels > 0) {
            c.x /= double(c.pixels);
            c.y /= double(c.pixels);
        }
        return c;
    }

    // Where a world-space point lands in the image (Vulkan's clip space: y down).
    Centroid projected(glm::vec3 world) const {
        scene::FrameState frame =
            scene::evaluate_frame(scene_.config, 0.0f, float(WIDTH) / float(HEIGHT), scene_.debug);
        glm::vec4 clip = frame.camera.projection * frame.camera.view * glm::vec4(world, 1.0f);
        return {(clip.x / clip.w * 0.5 + 0.5) * WIDTH, (clip.y / clip.w * 0.5 + 0.5) * HEIGHT, 1};
    }

    void expect_quad_at(double seconds, glm::vec3 world) {
        Centroid drawn = drawn_at(seconds);
        Centroid expected = projected(world);
        ASSERT_GE(drawn.pixels, 50u) << "t = " << seconds << ": the quad is not in the image";
        EXPECT_NEAR(drawn.x, expected.x, 1.0) << "t = " << seconds;
        EXPECT_NEAR(drawn.y, expected.y, 1.0) << "t = " << seconds;
    }

    std::atomic<uint32_t> messages_{0};
    app::LoadedScene scene_;
    std::unique_ptr<app::HeadlessSession> session_;
};

TEST_F(AnimatedQuad, LinearTranslation) {
    open("translate_linear.gltf");
    expect_quad_at(0.0, {-1, 0, 0});
    expect_quad_at(0.5, {-0.5f, 0, 0});
    expect_quad_at(1.0, {0, 0, 0});
    expect_quad_at(1.75, {0.75f, 0, 0});
    expect_quad_at(2.5, {-0.5f, 0, 0}); // looped: 2.5 s is 0.5 s into the 2 s clip
}

TEST_F(AnimatedQuad, AnimationChosenByName) {
    open("translate_linear.gltf", "rise");
    expect_quad_at(1.0, {0, -0.5f, 0});
    expect_quad_at(3.0, {0, 0.5f, 0});
}

TEST_F(AnimatedQuad, NoneIsTheRestPose) {
    open("translate_linear.gltf", "none");
    expect_quad_at(1.5, {0, 0, 0});
}

TEST_F(AnimatedQuad, StepJumpsAtTheKey) {
    open("translate_step.gltf");
    expect_quad_at(0.99, {-1, 0, 0});
    expect_quad_at(1.0, {0, 0.5f, 0});
    expect_quad_at(1.99, {0, 0.5f, 0});
}

TEST_F(AnimatedQuad, CubicSplineHermiteValue) {
    open("translate_cubic.gltf");
    expect_quad_at(1.0, {0, 0.5f, 0}); // make_animation_cases.py works it out
}

TEST_F(AnimatedQuad, RotationOf170DegreesGoesTheShortWay) {
    open("rotate_170.gltf");
    const float a = glm::radians(85.0f);
    expect_quad_at(1.0, {0.8f * std::cos(a), 0.8f * std::sin(a), 0}); // the long way: at -95 degrees
}

// Morph targets (make_morph_cases.py): with weights (a, b) the quad's centre is (0.4 a, 0.4 b).
TEST_F(AnimatedQuad, MorphTargetAtHalfWeightSitsHalfway) {
    open("morph_half.gltf"); // mesh.weights [0.5], no animation
    expect_quad_at(0.0, {0.2f, 0, 0});
}

TEST_F(AnimatedQuad, SparseMorphTargetWithNodeWeights) {
    open("morph_sparse.gltf"); // node.weights [0.25] over mesh.weights [1]
    expect_quad_at(0.0, {0.1f, 0, 0});
}

TEST_F(AnimatedQuad, AnimatedMorphWeights) {
    open("morph_weights.gltf"); // "linear": (0.5, 0.25) at 1 s, (0.75, 0.375) at 1.5 s
    expect_quad_at(1.0, {0.2f, 0.1f, 0});
    expect_quad_at(1.5, {0.3f, 0.15f, 0});
    expect_quad_at(1.0, {0.2f, 0.1f, 0}); // back again: every frame slot's blend follows the weights
}

TEST_F(AnimatedQuad, MorphWeightsStepJumpsAtTheKey) {
    open("morph_weights.gltf", "step");
    expect_quad_at(0.99, {0, 0, 0});
    expect_quad_at(1.0, {0.4f, 0.4f, 0});
}

TEST_F(AnimatedQuad, MorphWeightsCubicSpline) {
    open("morph_weights.gltf", "cubic");
    expect_quad_at(1.0, {0.2f, 0.2f, 0});
}

TEST_F(AnimatedQuad, MorphWeightsWithNoAnimationAreTheMeshWeights) {
    open("morph_weights.gltf", "none"); // mesh.weights [0, 1]
    expect_quad_at(1.0, {0, 0.4f, 0});
}

} // namespace
