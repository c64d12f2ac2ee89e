// The built-in default scene drawn offscreen: the point light's cube in the light's own colour, and
// under the directional light alone every pixel as the shading definition gives it
// (lighting_reference.h) from the normal and diffuse colour that the renderer's debug views report
// for that pixel.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "lighting_reference.h"
#include "offscreen_frames.h"
#include "scene/eval/frame_state.h"

namespace {

constexpr uint32_t WIDTH = 320;
constexpr uint32_t HEIGHT = 180;
// The camera orbits at 0.3 rad/s: at 13 s it looks from -X/-Z, so the crates' faces that turn away
// from the directional light (ambient only) are in view beside their lit tops and the floor, and
// the point light's cube is in plain view above them.
constexpr double TIME = 13.0;
// 8-bit sRGB codes: the normal view's quantisation (1/255 per component) moves N.L by at most
// 0.007, about 2 codes at the darkest lit values; lavapipe's float maths adds well under one.
constexpr int TOLERANCE = 3;

struct Rgb {
    int r = 0, g = 0, b = 0;
};

Rgb pixel(const image::Rgba8Image& image, uint32_t x, uint32_t y) {
    const uint8_t* p = &image.pixels[(size_t(y) * image.width + x) * 4];
    return {p[0], p[1], p[2]};
}

int channel_diff(Rgb a, Rgb b) {
    return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

std::string text(Rgb c) {
    return "(" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + ")";
}

// One device and the uploaded default scene; frames are drawn at TIME with whatever lights and
// debug view the test sets.
class DefaultScene : public testing::Test {
protected:
    void SetUp() override {
        scene_ = test::load_scene({});
        scene_.config.shadows.reset(); // the per-pixel reference below has no shadow term (the Shadows tests)
        frames_ = std::make_unique<test::OffscreenFrames>(scene_, scene::DebugView::None,
                                                          VkExtent2D{WIDTH, HEIGHT}, messages_);
    }
    void TearDown() override {
        frames_.reset();
        EXPECT_EQ(messages_.load(), 0u) << "the validation layer reported messages (see stderr)";
    }

    image::Rgba8Image draw(scene::DebugView view) {
        image::Rgba8Image image = frames_->draw(scene_.config, view, TIME);
        EXPECT_EQ(image.width, WIDTH);
        EXPECT_EQ(image.height, HEIGHT);
        return image;
    }

    std::atomic<uint32_t> messages_{0}; // outlives the frames: the layer reports until the end
    test::Scene scene_;                 // the frames keep a reference to its model
    std::unique_ptr<test::OffscreenFrames> frames_;
};

// The light cube is unlit: every pixel well inside its outline is the light's diffuse colour.
TEST_F(DefaultScene, PointLightCubeHasTheLightsColour) {
    ASSERT_EQ(scene_.config.points.size(), 1u);
    ASSERT_TRUE(scene_.config.light_cubes);
    const image::Rgba8Image image = draw(scene::DebugView::None);

    const scene::FrameState frame =
        scene::evaluate_frame(scene_.config, float(TIME), float(WIDTH) / float(HEIGHT), scene::DebugView::None);
    const glm::vec3 light = glm::vec3(frame.points.lights[0].position);
    const glm::vec4 clip = frame.camera.projection * frame.camera.view * glm::vec4(light, 1.0f);
    ASSERT_GT(clip.w, 0.0f) << "the light is behind the camera";
    const double cx = (clip.x / clip.w * 0.5 + 0.5) * WIDTH; // Vulkan: clip y points down already
    const double cy = (clip.y / clip.w * 0.5 + 0.5) * HEIGHT;
    // The cube's edge is 0.2, so the sphere of radius 0.1 round the light is inside it; pixels whose
    // centre is within 60% of that sphere's image radius are inside the cube's outline.
    const double distance = glm::length(light - glm::vec3(frame.camera.position));
    const double focal = HEIGHT / 2.0 / std::tan(glm::radians(double(scene_.config.camera.fov_deg)) / 2.0);
    const double radius = 0.6 * focal * 0.1 / distance;
    ASSERT_GT(radius, 1.5) << "the cube is too small in the image to test";

    const glm::vec3 colour = scene_.config.points[0].diffuse;
    const Rgb want{lighting::srgb8(colour.r), lighting::srgb8(colour.g), lighting::srgb8(colour.b)};
    uint32_t inside = 0;
    for (uint32_t y = 0; y < HEIGHT; ++y) {
        for (uint32_t x = 0; x < WIDTH; ++x) {
            if (std::hypot(x + 0.5 - cx, y + 0.5 - cy) > radius)
                continue;
            ++inside;
            const Rgb got = pixel(image, x, y);
            EXPECT_LE(channel_diff(got, want), 1)
                << "pixel (" << x << ", " << y << "): " << text(got) << ", the light is " << text(want);
        }
    }
    EXPECT_GE(inside, 4u) << "cube centre at (" << cx << ", " << cy << "), radius " << radius;
    std::cout << "  " << inside << " pixels inside the cube's outline\n";
}

// Directional light alone, its specular off: every surface pixel is
// Kd * (ambient + diffuse * max(N.L, 0)), with N from the normal view (the normal-mapped normal the
// lighting used, in world space) and Kd from the diffuse view, both of the same pixel.
TEST_F(DefaultScene, DirectionalLightAsDefined) {
    ASSERT_TRUE(scene_.config.directional);
    scene::SceneConfig& config = scene_.config;
    config.directional->specular = glm::vec3(0.0f);
    config.points.clear();
    config.spot.reset();
    config.light_cubes = false;
    const scene::DirectionalConfig light = *config.directional;

    const image::Rgba8Image normals = draw(scene::DebugView::Normals);
    const image::Rgba8Image diffuse = draw(scene::DebugView::Diffuse);
    const image::Rgba8Image lit = draw(scene::DebugView::None);

    const glm::dvec3 to_light = glm::normalize(-glm::dvec3(light.direction));
    uint32_t surface = 0, facing = 0, turned_away = 0, over = 0;
    int worst = 0;
    for (uint32_t y = 0; y < HEIGHT; ++y) {
        for (uint32_t x = 0; x < WIDTH; ++x) {
            const Rgb code = pixel(normals, x, y);
            glm::dvec3 n(code.r, code.g, code.b);
            n = n / 255.0 * 2.0 - 1.0;
            // The background's clear colour decodes to a vector of length 0.52: no surface there.
            if (std::abs(glm::length(n) - 1.0) > 0.03)
                continue;
            ++surface;
            const double n_dot_l = std::max(glm::dot(glm::normalize(n), to_light), 0.0);
            facing += n_dot_l > 0.5;
            turned_away += n_dot_l == 0.0;

            const Rgb kd_code = pixel(diffuse, x, y);
            const glm::dvec3 kd(lighting::srgb8_to_linear(uint8_t(kd_code.r)),
                                lighting::srgb8_to_linear(uint8_t(kd_code.g)),
                                lighting::srgb8_to_linear(uint8_t(kd_code.b)));
            const glm::dvec3 linear = kd * (glm::dvec3(light.ambient) + glm::dvec3(light.diffuse) * n_dot_l);
            const Rgb want{lighting::srgb8(linear.r), lighting::srgb8(linear.g), lighting::srgb8(linear.b)};
            const Rgb got = pixel(lit, x, y);
            const int diff = channel_diff(got, want);
            worst = std::max(worst, diff);
            if (diff > TOLERANCE && ++over <= 5)
                ADD_FAILURE() << "pixel (" << x << ", " << y << "): " << text(got) << ", the definition gives "
                              << text(want) << " (N.L " << n_dot_l << ", Kd code " << text(kd_code) << ")";
        }
    }
    EXPECT_EQ(over, 0u) << "pixels off by more than " << TOLERANCE << " (worst " << worst << ")";
    // The check covers most of the frame, lit and unlit sides alike.
    EXPECT_GT(surface, WIDTH * HEIGHT / 2);
    EXPECT_GT(facing, 2000u);
    EXPECT_GT(turned_away, 500u);
    std::cout << "  " << surface << " surface pixels (" << facing << " facing the light, " << turned_away
              << " turned away), worst difference " << worst << "\n";
}

} // namespace
