// Animated node transforms drawn offscreen: at each tested time the quad of tests/data/animation
// (made by make_animation_cases.py) is where the interpolated transform puts it, its pixel centroid
// within 1 px of the projected position worked out by hand.
#include <cmath>

#include "front_view.h"

namespace {

using test::AnimatedQuad;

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

} // namespace
