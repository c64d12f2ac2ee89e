// evaluate_frame: orbits at hand-computed times, the flashlight, Vulkan clip space, and the
// features a frame is drawn with (which lights are lit, shading model, debug view).
#include <cmath>

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include "scene/eval/frame_state.h"

namespace scene {
namespace {

constexpr float EPS = 1e-5f;
const float HALF_PI = glm::half_pi<float>();

void expect_near(const glm::vec3& actual, const glm::vec3& expected, float eps = EPS) {
    EXPECT_NEAR(actual.x, expected.x, eps);
    EXPECT_NEAR(actual.y, expected.y, eps);
    EXPECT_NEAR(actual.z, expected.z, eps);
}
// The xyz of a uniform-block vec4 (w is padding, except camera.position's 1).
void expect_near(const glm::vec4& actual, const glm::vec3& expected) {
    expect_near(glm::vec3(actual), expected);
}

glm::vec3 ndc_of(const gpu::CameraBlock& camera, const glm::vec3& world) {
    const glm::vec4 clip = camera.projection * camera.view * glm::vec4(world, 1.0f);
    return glm::vec3(clip) / clip.w;
}

FrameState frame_at(const SceneConfig& config, float seconds) {
    return evaluate_frame(config, seconds, 16.0f / 9.0f, DebugView::None);
}

TEST(FrameState, CameraOrbitsItsTarget) {
    SceneConfig config = default_scene_config(); // radius 5, height 1, speed 0.5
    expect_near(frame_at(config, 0.0f).camera.position, {0.0f, 1.0f, 5.0f});
    expect_near(frame_at(config, HALF_PI / 0.5f).camera.position, {5.0f, 1.0f, 0.0f});
    config.camera.target = {1.0f, 2.0f, -1.0f};
    expect_near(frame_at(config, HALF_PI / 0.5f).camera.position, {6.0f, 3.0f, -1.0f});
    EXPECT_FLOAT_EQ(frame_at(config, 0.0f).camera.position.w, 1.0f);
}

TEST(FrameState, FixedCameraStaysPut) {
    SceneConfig config = default_scene_config();
    config.camera.orbit.reset();
    config.camera.position = {3.0f, 4.0f, 5.0f};
    expect_near(frame_at(config, 7.0f).camera.position, {3.0f, 4.0f, 5.0f});
}

TEST(FrameState, PointLightsOrbitTheOrigin) {
    SceneConfig config = default_scene_config(); // one light: radius 2, height 1, speed 1
    PointConfig fixed;
    fixed.position = {-1.0f, 2.0f, -3.0f};
    config.points.push_back(fixed);

    const FrameState start = frame_at(config, 0.0f);
    ASSERT_EQ(start.features.point_lights, 2u);
    expect_near(start.points.lights[0].position, {0.0f, 1.0f, 2.0f});
    expect_near(frame_at(config, HALF_PI).points.lights[0].position, {2.0f, 1.0f, 0.0f});
    expect_near(frame_at(config, HALF_PI).points.lights[1].position, {-1.0f, 2.0f, -3.0f});

    const gpu::PointLight& light = start.points.lights[0];
    expect_near(light.ambient, glm::vec3(0.05f));
    expect_near(light.diffuse, glm::vec3(0.8f));
    expect_near(light.specular, glm::vec3(1.0f));
    expect_near(light.attenuation, {1.0f, 0.09f, 0.032f});

    config.points[0].orbit_center = {10.0f, 0.0f, 0.0f}; // set by fit_to_model
    expect_near(frame_at(config, 0.0f).points.lights[0].position, {10.0f, 1.0f, 2.0f});
}

TEST(FrameState, FlashlightFollowsTheCamera) {
    SceneConfig config = default_scene_config();
    config.camera.target = {0.0f, 1.0f, 0.0f};
    const float t = 1.3f;
    const FrameState frame = frame_at(config, t);
    const glm::vec3 eye = frame.camera.position;
    expect_near(frame.spot.position, eye);
    EXPECT_TRUE(frame.features.spot);
    expect_near(frame.spot.direction, glm::normalize(config.camera.target - eye));
    EXPECT_NEAR(frame.spot.cone.x, std::cos(glm::radians(12.5f)), EPS);
    EXPECT_NEAR(frame.spot.cone.y, std::cos(glm::radians(15.0f)), EPS);
    expect_near(frame.spot.diffuse, glm::vec3(1.0f));
    expect_near(frame.spot.attenuation, {1.0f, 0.09f, 0.032f});
}

TEST(FrameState, FixedSpotUsesItsOwnPlacement) {
    SceneConfig config = default_scene_config();
    config.spot->follow_camera = false;
    config.spot->position = {0.0f, 5.0f, 0.0f};
    config.spot->direction = {0.0f, -3.0f, 0.0f};
    const FrameState frame = frame_at(config, 2.0f);
    expect_near(frame.spot.position, {0.0f, 5.0f, 0.0f});
    expect_near(frame.spot.direction, {0.0f, -1.0f, 0.0f});
}

TEST(FrameState, SwitchedOffLightsAreDark) {
    SceneConfig config = default_scene_config();
    config.spot->on = false;
    FrameState frame = frame_at(config, 0.0f);
    EXPECT_FALSE(frame.features.spot);
    EXPECT_TRUE(frame.features.directional);
    EXPECT_EQ(frame.features.point_lights, 1u);
    expect_near(frame.spot.diffuse, glm::vec3(0.0f));
    expect_near(frame.spot.specular, glm::vec3(0.0f));

    config.directional.reset();
    config.spot.reset();
    config.points.clear();
    frame = frame_at(config, 0.0f);
    EXPECT_FALSE(frame.features.directional);
    expect_near(frame.directional.diffuse, glm::vec3(0.0f));
    EXPECT_FALSE(frame.features.spot);
    EXPECT_EQ(frame.features.point_lights, 0u);
}

TEST(FrameState, DirectionalIsNormalized) {
    SceneConfig config = default_scene_config();
    config.directional->direction = {0.0f, -1e30f, 0.0f}; // huge components must not overflow
    const FrameState frame = frame_at(config, 0.0f);
    expect_near(frame.directional.direction, {0.0f, -1.0f, 0.0f});
    expect_near(frame.directional.ambient, glm::vec3(0.05f));
    expect_near(frame.directional.specular, glm::vec3(0.5f));
}

TEST(FrameState, ProjectionIsVulkanClipSpace) {
    SceneConfig config = default_scene_config();
    config.camera.orbit.reset();
    config.camera.position = {0.0f, 0.0f, 5.0f};
    const FrameState frame = frame_at(config, 0.0f);
    // Vulkan's y points down: a point above the target lands in the upper half, at negative y.
    EXPECT_LT(ndc_of(frame.camera, {0.0f, 1.0f, 0.0f}).y, 0.0f);
    EXPECT_GT(ndc_of(frame.camera, {1.0f, 0.0f, 0.0f}).x, 0.0f);
    // Depth 0..1: the near plane maps to 0, the far plane to 1.
    EXPECT_NEAR(ndc_of(frame.camera, {0.0f, 0.0f, 5.0f - 0.1f}).z, 0.0f, 1e-4f);
    EXPECT_NEAR(ndc_of(frame.camera, {0.0f, 0.0f, 5.0f - 100.0f}).z, 1.0f, 1e-4f);
    expect_near(ndc_of(frame.camera, glm::vec3(0.0f)) * glm::vec3(1.0f, 1.0f, 0.0f), glm::vec3(0.0f));
}

TEST(FrameState, LookingStraightDownStaysFinite) {
    SceneConfig config = default_scene_config();
    config.camera.orbit.reset();
    config.camera.position = {0.0f, 10.0f, 0.0f};
    const glm::vec3 below = ndc_of(frame_at(config, 0.0f).camera, glm::vec3(0.0f));
    EXPECT_TRUE(std::isfinite(below.x) && std::isfinite(below.y) && std::isfinite(below.z));
    expect_near(below * glm::vec3(1.0f, 1.0f, 0.0f), glm::vec3(0.0f));
    // As if tilted down from looking along -Z: -Z is up on the screen (negative y in Vulkan).
    EXPECT_LT(ndc_of(frame_at(config, 0.0f).camera, {0.0f, 0.0f, -1.0f}).y, 0.0f);
}

TEST(FrameState, FeaturesCarryShadingAndDebugView) {
    SceneConfig config = default_scene_config();
    EXPECT_EQ(frame_at(config, 0.0f).features.shading, Shading::Phong);
    EXPECT_EQ(frame_at(config, 0.0f).features.debug, DebugView::None);
    config.shading = Shading::Blinn;
    const FrameState frame = evaluate_frame(config, 0.0f, 1.0f, DebugView::Tangents);
    EXPECT_EQ(frame.features.shading, Shading::Blinn);
    EXPECT_EQ(frame.features.debug, DebugView::Tangents);
}

TEST(FrameState, PointLightsBeyondTheLimitAreNotLit) {
    SceneConfig config = default_scene_config();
    config.points.resize(gpu::MAX_POINT_LIGHTS + 3);
    EXPECT_EQ(frame_at(config, 0.0f).features.point_lights, gpu::MAX_POINT_LIGHTS);
}

TEST(FrameState, BackgroundIsCopied) {
    SceneConfig config = default_scene_config();
    config.background = {0.2f, 0.3f, 0.4f};
    expect_near(frame_at(config, 0.0f).background, {0.2f, 0.3f, 0.4f});
}

} // namespace
} // namespace scene
