// Animated models drawn headless: at each tested time the quad of tests/data/animation (made by
// make_animation_cases.py) is where the interpolated transform puts it, its pixel centroid within
// 1 px of the projected position worked out by hand.
#include <cmath>
#include <string>

#include "front_view.h"

namespace {

class AnimatedQuad : public test::FrontView {
protected:
    void open(const std::string& model, const std::string& animation = "") {
        app::SceneOptions options;
        options.model = "animation/" + model;
        options.debug = "diffuse"; // the white quad, whatever the lights
        options.animation = animation;
        FrontView::open(options);
    }

    // The quad's pixels at `seconds` are centred on `world`.
    void expect_quad_at(double seconds, glm::vec3 world) {
        expect_pixels_centred_at(
            drawn_at(seconds), [](const uint8_t* p) { return p[0] > 128; }, world,
            "the quad at t = " + std::to_string(seconds));
    }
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
