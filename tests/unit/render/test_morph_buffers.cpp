// Morph targets drawn offscreen: each quad's pixel centroid within 1 px of where its blended
// weights put it.
#include "front_view.h"

namespace {

using test::AnimatedQuad;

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
