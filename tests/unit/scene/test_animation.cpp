// Keyframe sampling, node poses and --animation against values worked out by hand, on samplers
// built here and on the generated models of tests/data/animation (make_animation_cases.py).
#include <cmath>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "base/input_error.h"
#include "scene/animation.h"
#include "scene/import/gltf/loader.h"
#include "scene/config/scene_config.h"

namespace {

using scene::AnimationSampler;
using scene::Interpolation;

const std::string DATA = std::string(VKPHONG_SOURCE_DIR) + "/tests/data/animation/";

AnimationSampler vec3_sampler(Interpolation interpolation, std::vector<float> times, std::vector<float> values) {
    AnimationSampler s;
    s.times = std::move(times);
    s.values = std::move(values);
    s.components = 3;
    s.interpolation = interpolation;
    return s;
}

glm::vec3 at(const AnimationSampler& s, float t) {
    float v[3];
    scene::sample(s, t, false, v);
    return {v[0], v[1], v[2]};
}

void expect_near(glm::vec3 actual, glm::vec3 expected, float tolerance = 1e-6f) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

TEST(Animation, LinearInterpolatesAndHoldsTheEnds) {
    AnimationSampler s = vec3_sampler(Interpolation::Linear, {1, 3}, {0, 0, 0, 4, -2, 8});
    expect_near(at(s, 2.0f), {2, -1, 4});
    expect_near(at(s, 1.5f), {1, -0.5f, 2});
    expect_near(at(s, 0.0f), {0, 0, 0}); // before the first key: the first value
    expect_near(at(s, 9.0f), {4, -2, 8}); // after the last: the last value
}

TEST(Animation, StepJumpsExactlyAtTheKey) {
    AnimationSampler s = vec3_sampler(Interpolation::Step, {0, 1, 2}, {-1, 0, 0, 0, 0.5f, 0, 1, 0, 0});
    expect_near(at(s, std::nextafter(1.0f, 0.0f)), {-1, 0, 0});
    expect_near(at(s, 1.0f), {0, 0.5f, 0});
    expect_near(at(s, 1.99f), {0, 0.5f, 0});
    expect_near(at(s, 2.0f), {1, 0, 0});
}

TEST(Animation, CubicSplineIsTheHermiteValueWithTangentsScaledByTheInterval) {
    // Keys at 0 and 2: p0 = 1, m0 = 3 (out-tangent), p1 = 5, m1 = -1 (in-tangent), per second.
    AnimationSampler s = vec3_sampler(Interpolation::CubicSpline, {0, 2},
                                      {9, 9, 9, 1, 0, 0, 3, 0, 0, /* key 1 */ -1, 0, 0, 5, 0, 0, 9, 9, 9});
    // s = 0.25: h00 = 0.84375, h10 = 0.140625, h01 = 0.15625, h11 = -0.046875; interval 2.
    const float expected = 0.84375f * 1 + 0.140625f * 2 * 3 + 0.15625f * 5 + -0.046875f * 2 * -1;
    EXPECT_NEAR(at(s, 0.5f).x, expected, 1e-5f);
    EXPECT_NEAR(at(s, 0.0f).x, 1.0f, 1e-6f); // the tangents of the ends never show as values
    EXPECT_NEAR(at(s, 2.0f).x, 5.0f, 1e-6f);
    EXPECT_NEAR(at(s, 7.0f).x, 5.0f, 1e-6f);
}

TEST(Animation, RotationTakesTheShortWayAndStaysUnit) {
    // Identity to 170 degrees about +Z, the second key stored negated: halfway is +85 degrees.
    const float half = glm::radians(170.0f) / 2;
    AnimationSampler s;
    s.times = {0, 2};
    s.values = {0, 0, 0, 1, 0, 0, -std::sin(half), -std::cos(half)};
    s.components = 4;
    s.interpolation = Interpolation::Linear;
    float q[4];
    scene::sample(s, 1.0f, true, q);
    const glm::quat expected = glm::angleAxis(glm::radians(85.0f), glm::vec3(0, 0, 1));
    EXPECT_NEAR(std::abs(q[0] * expected.x + q[1] * expected.y + q[2] * expected.z + q[3] * expected.w), 1.0f, 1e-5f);
    EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0f, 1e-5f);
}

TEST(Animation, ClipTimeLoops) {
    EXPECT_FLOAT_EQ(scene::clip_time(0.5, 2.0f), 0.5f);
    EXPECT_FLOAT_EQ(scene::clip_time(2.5, 2.0f), 0.5f);
    EXPECT_FLOAT_EQ(scene::clip_time(-0.5, 2.0f), 1.5f);
    EXPECT_FLOAT_EQ(scene::clip_time(5.0, 0.0f), 0.0f); // a single key: always its value
}

TEST(Animation, PoseComposesTheHierarchy) {
    scene::Model m = scene::load_gltf(DATA + "rotate_170.gltf", {});
    ASSERT_EQ(m.rig.animations.size(), 1u);
    scene::Pose pose;
    scene::evaluate_pose(m.rig, {0}, 1.0, pose);
    const glm::vec3 quad = glm::vec3(pose.node_world[1] * glm::vec4(0, 0, 0, 1));
    const float a = glm::radians(85.0f);
    expect_near(quad, {0.8f * std::cos(a), 0.8f * std::sin(a), 0}, 1e-5f);
}

TEST(Animation, RestPoseIsTheLoadersPlacement) {
    scene::Model m = scene::load_gltf(DATA + "rotate_170.gltf", {});
    scene::Pose pose;
    scene::evaluate_pose(m.rig, {}, 1.0, pose);
    ASSERT_EQ(m.draws.size(), 1u);
    EXPECT_EQ(pose.node_world[m.draws[0].node], m.draws[0].world); // bit for bit
}

TEST(Animation, LoaderReadsChannelsAndDurations) {
    scene::Model m = scene::load_gltf(DATA + "translate_linear.gltf", {});
    ASSERT_EQ(m.rig.animations.size(), 2u);
    EXPECT_EQ(m.rig.animations[0].name, "slide");
    EXPECT_EQ(m.rig.animations[1].name, "rise");
    EXPECT_FLOAT_EQ(m.rig.animations[0].duration, 2.0f);
    EXPECT_FLOAT_EQ(m.rig.animations[1].duration, 4.0f);
    ASSERT_EQ(m.rig.animations[0].channels.size(), 1u);
    EXPECT_EQ(m.rig.animations[0].channels[0].path, scene::AnimatedPath::Translation);
    EXPECT_EQ(m.rig.animations[0].samplers[0].components, 3u);

    scene::Model cubic = scene::load_gltf(DATA + "translate_cubic.gltf", {});
    scene::Pose pose;
    scene::evaluate_pose(cubic.rig, {0}, 1.0, pose);
    expect_near(glm::vec3(pose.node_world[0][3]), {0, 0.5f, 0}, 1e-6f);
}

TEST(Animation, SelectionByIndexNameAllNone) {
    scene::Model m = scene::load_gltf(DATA + "translate_linear.gltf", {});
    EXPECT_EQ(scene::select_animations(m.rig, ""), std::vector<uint32_t>{0});
    EXPECT_EQ(scene::select_animations(m.rig, "none"), std::vector<uint32_t>{});
    EXPECT_EQ(scene::select_animations(m.rig, "all"), (std::vector<uint32_t>{0, 1}));
    EXPECT_EQ(scene::select_animations(m.rig, "1"), std::vector<uint32_t>{1});
    EXPECT_EQ(scene::select_animations(m.rig, "rise"), std::vector<uint32_t>{1});
    auto error = [&](const std::string& choice) {
        try {
            scene::select_animations(m.rig, choice);
        } catch (const base::InputError& e) {
            return std::string(e.what());
        }
        return std::string("(selected)");
    };
    EXPECT_EQ(error("2"), "--animation: index 2 is out of range (the model has 2 animations)");
    EXPECT_EQ(error("walk"), "--animation: no animation named 'walk' (the model has 'slide', 'rise')");
    EXPECT_EQ(scene::select_animations(scene::Rig{}, ""), std::vector<uint32_t>{}); // nothing to play
    EXPECT_EQ(error("-1"), "--animation: no animation named '-1' (the model has 'slide', 'rise')");
}

TEST(Animation, ViewerStepsThroughTheAnimationsAllAndNone) {
    scene::Model m = scene::load_gltf(DATA + "translate_linear.gltf", {});
    std::vector<uint32_t> choice{0};
    std::vector<std::string> seen;
    for (int i = 0; i < 4; ++i) {
        choice = scene::step_selection(m.rig, choice, 1);
        seen.push_back(scene::selection_name(m.rig, choice));
    }
    EXPECT_EQ(seen, (std::vector<std::string>{"rise", "all animations", "no animation", "slide"}));
    EXPECT_EQ(scene::step_selection(m.rig, {0}, -1), std::vector<uint32_t>{}); // [ from the first: none
    scene::Model one = scene::load_gltf(DATA + "rotate_170.gltf", {});
    EXPECT_EQ(scene::step_selection(one.rig, {0}, 1), std::vector<uint32_t>{}); // one: no separate "all"
    EXPECT_EQ(scene::step_selection(one.rig, {}, 1), std::vector<uint32_t>{0});
}

TEST(Animation, FramingCoversTheClip) {
    scene::Model m = scene::load_gltf(DATA + "translate_linear.gltf", {});
    scene::Bounds rest = scene::animated_bounds(m, {});
    EXPECT_EQ(rest.min, m.bounds.min);
    EXPECT_EQ(rest.max, m.bounds.max);
    scene::Bounds slide = scene::animated_bounds(m, {0});
    EXPECT_NEAR(slide.min.x, -1.1f, 1e-4f);
    EXPECT_NEAR(slide.max.x, 1.1f, 1e-4f);
    EXPECT_NEAR(slide.max.y, 0.1f, 1e-6f);
}

} // namespace
