// Skinned models drawn headless (tests/data/skins, made by make_skin_cases.py): the strip's
// green half, bent 90 degrees by its bone at t = 1, is where the joint matrix puts it (pixel
// centroid within 1 px of the projected position), and a normal-mapped strip's lighting turns
// with the bone (the debug normals view, where the tangent must turn with it too); a morphed
// strip is blended before it is skinned.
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
const std::string DATA = std::string(VKPHONG_SOURCE_DIR) + "/tests/data/";

struct Pixel {
    double x = 0, y = 0;
};

class SkinnedStrip : public testing::Test {
protected:
    void open(const std::string& model, const std::string& debug) {
        app::SceneOptions options;
        options.model = DATA + "skins/" + model;
        options.scene_file = DATA + "animation/front.json"; // fixed camera at (0, 0, 4), black background
        options.size = std::to_string(WIDTH) + "x" + std::to_string(HEIGHT);
        options.debug = debug;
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

    // The centre of the green (bone) half's pixels at `seconds` is at `world`.
    void expect_green_half_at(double seconds, glm::vec3 world) {
        image::Rgba8Image image = drawn_at(seconds);
        double x = 0, y = 0;
        size_t pixels = 0;
        for (uint32_t py = 0; py < image.height; ++py) {
            for (uint32_t px = 0; px < image.width; ++px) {
                const uint8_t* p = &image.pixels[(size_t(py) * image.width + px) * 4];
                if (p[1] > 128 && p[0] < 64) {
                    x += px + 0.5;
                    y += py + 0.5;
                    ++pixels;
                }
            }
        }
        ASSERT_GE(pixels, 50u) << "t = " << seconds << ": the green half is not in the image";
        Pixel expected = projected(world);
        EXPECT_NEAR(x / double(pixels), expected.x, 1.0) << "t = " << seconds;
        EXPECT_NEAR(y / double(pixels), expected.y, 1.0) << "t = " << seconds;
    }

    // The colour of the pixel under a world-space point.
    std::array<int, 3> colour_at(const image::Rgba8Image& image, glm::vec3 world) const {
        Pixel p = projected(world);
        const uint8_t* c = &image.pixels[(size_t(p.y) * image.width + size_t(p.x)) * 4];
        return {c[0], c[1], c[2]};
    }

    std::atomic<uint32_t> messages_{0};
    app::LoadedScene scene_;
    std::unique_ptr<app::HeadlessSession> session_;
};

TEST_F(SkinnedStrip, BoneBends90DegreesAtOneSecond) {
    open("strip.gltf", "diffuse"); // the vertex colours, whatever the lights
    expect_green_half_at(0.0, {0.25f, 0, 0});
    const float a = glm::radians(45.0f);
    expect_green_half_at(0.5, {0.25f * std::cos(a), 0.25f * std::sin(a), 0});
    expect_green_half_at(1.0, {0, 0.25f, 0});
}

TEST_F(SkinnedStrip, MorphTargetsBlendBeforeSkinning) {
    // The green half is the second primitive (its skin vertices do not start at vertex 0) and its
    // morph target moves it 0.1 along the bone before the bone turns it.
    open("strip_morphed.gltf", "diffuse");
    expect_green_half_at(0.0, {0.35f, 0, 0});
    expect_green_half_at(1.0, {0, 0.35f, 0});
}

TEST_F(SkinnedStrip, NormalMappedLightingTurnsWithTheBone) {
    open("strip_normal_map.gltf", "normals");
    // World normal (0.6, 0, 0.8) at rest, shown as n * 0.5 + 0.5 in bytes: (204, 128, 230).
    image::Rgba8Image rest = drawn_at(0.0);
    const std::array<int, 3> tilted_x{204, 128, 230};
    for (glm::vec3 point : {glm::vec3(-0.25f, 0, 0), glm::vec3(0.25f, 0, 0)}) {
        std::array<int, 3> c = colour_at(rest, point);
        for (int i = 0; i < 3; ++i)
            EXPECT_NEAR(c[i], tilted_x[i], 2) << "channel " << i;
    }
    // At t = 1 the bone has turned 90 degrees about +Z, the tangent with it: (0, 0.6, 0.8).
    image::Rgba8Image bent = drawn_at(1.0);
    std::array<int, 3> c = colour_at(bent, {0, 0.3f, 0});
    const std::array<int, 3> tilted_y{128, 204, 230};
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(c[i], tilted_y[i], 3) << "channel " << i;
    c = colour_at(bent, {-0.25f, 0, 0}); // the root half has not moved
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(c[i], tilted_x[i], 2) << "channel " << i;
}

} // namespace
