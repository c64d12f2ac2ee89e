// Morph targets: blending, the loader's deltas (sparse ones too), rest weights (mesh, then node)
// and animated ones, and framing, against the values tests/data/animation/make_morph_cases.py
// works out by hand.
#include <string>

#include <gtest/gtest.h>

#include "base/input_error.h"
#include "scene/import/gltf/loader.h"
#include "scene/model.h"
#include "scene/morph_targets.h"
#include "scene/config/scene_config.h"

namespace {

const std::string DATA = std::string(VKPHONG_SOURCE_DIR) + "/tests/data/animation/";

// The morphed quad's corners' x and y extent with the weights `pose` (or the rest) gives.
scene::Bounds blended_extent(const scene::Model& m, const std::vector<float>& weights) {
    const scene::Primitive& prim = m.primitives[0];
    std::vector<scene::Vertex> out(prim.vertex_count);
    const scene::NodeRest& node = m.rig.nodes[m.draws[0].node];
    scene::blend_morph(m.morphs[size_t(prim.morph)], &m.vertices[size_t(prim.vertex_offset)],
                       {weights.data() + node.weights_offset, node.weight_count}, out.data());
    scene::Bounds b{out[0].position, out[0].position};
    for (const scene::Vertex& v : out) {
        b.min = glm::min(b.min, v.position);
        b.max = glm::max(b.max, v.position);
    }
    return b;
}

TEST(MorphTargets, BlendAddsWeightedDeltasAndRenormalisesDirections) {
    scene::MorphTargets targets;
    targets.target_count = 2;
    targets.vertex_count = 1;
    targets.positions = {{1, 0, 0}, {0, 2, 0}};
    targets.normals = {{1, 0, -1}, {0, 0, 0}};
    targets.tangents = {{0, 1, 0}, {0, 0, 0}};
    scene::Vertex base;
    base.normal = {0, 0, 1};
    base.tangent = {1, 0, 0, -1};
    scene::Vertex out;
    const std::vector<float> weights{0.5f, 0.25f};
    scene::blend_morph(targets, &base, weights, &out);
    EXPECT_FLOAT_EQ(out.position.x, 0.5f);
    EXPECT_FLOAT_EQ(out.position.y, 0.5f);
    // (0.5, 0, 0.5) normalised; the tangent (1, 0.5, 0) normalised, its handedness kept.
    EXPECT_FLOAT_EQ(out.normal.x, 0.70710677f);
    EXPECT_FLOAT_EQ(out.normal.z, 0.70710677f);
    EXPECT_FLOAT_EQ(out.tangent.x, 0.8944272f);
    EXPECT_FLOAT_EQ(out.tangent.y, 0.4472136f);
    EXPECT_EQ(out.tangent.w, -1.0f);
}

TEST(MorphTargets, MeshWeightsAreTheRestShape) {
    scene::Model m = scene::load_gltf(DATA + "morph_half.gltf", {});
    ASSERT_EQ(m.morphs.size(), 1u);
    ASSERT_EQ(m.primitives[0].morph, 0);
    EXPECT_EQ(m.rig.rest_weights, std::vector<float>{0.5f});
    scene::Bounds b = blended_extent(m, m.rig.rest_weights);
    EXPECT_FLOAT_EQ(b.min.x, -0.1f);
    EXPECT_FLOAT_EQ(b.max.x, 0.5f);
    // The model's bounds (what the camera frames) are the weighted shape's.
    EXPECT_FLOAT_EQ(m.bounds.max.x, 0.5f);
    EXPECT_FLOAT_EQ(m.bounds.min.x, -0.1f);
}

TEST(MorphTargets, SparseTargetAndNodeWeightsOverTheMesh) {
    scene::Model m = scene::load_gltf(DATA + "morph_sparse.gltf", {});
    EXPECT_EQ(m.rig.rest_weights, std::vector<float>{0.25f}); // node.weights, not mesh.weights [1]
    const scene::MorphTargets& targets = m.morphs[0];
    ASSERT_EQ(targets.positions.size(), 4u);
    EXPECT_EQ(targets.positions[0], glm::vec3(0.0f));
    EXPECT_EQ(targets.positions[1], glm::vec3(0.8f, 0, 0));
    EXPECT_EQ(targets.positions[2], glm::vec3(0.8f, 0, 0));
    EXPECT_EQ(targets.positions[3], glm::vec3(0.0f));
    EXPECT_TRUE(targets.normals.empty());
    EXPECT_FLOAT_EQ(blended_extent(m, m.rig.rest_weights).max.x, 0.3f);
}

TEST(MorphTargets, AnimatedWeightsOverrideTheRest) {
    scene::Model m = scene::load_gltf(DATA + "morph_weights.gltf", {});
    ASSERT_EQ(m.rig.animations.size(), 3u);
    scene::Pose pose;
    scene::evaluate_pose(m.rig, {}, 1.0, pose);
    EXPECT_EQ(pose.weights, (std::vector<float>{0, 1})); // mesh.weights
    scene::evaluate_pose(m.rig, {0}, 1.0, pose);         // linear
    EXPECT_FLOAT_EQ(pose.weights[0], 0.5f);
    EXPECT_FLOAT_EQ(pose.weights[1], 0.25f);
    scene::evaluate_pose(m.rig, {1}, 0.99, pose); // step
    EXPECT_EQ(pose.weights, (std::vector<float>{0, 0}));
    scene::evaluate_pose(m.rig, {1}, 1.0, pose);
    EXPECT_EQ(pose.weights, (std::vector<float>{1, 1}));
    scene::evaluate_pose(m.rig, {2}, 1.0, pose); // cubic, zero tangents: the Hermite midpoint
    EXPECT_FLOAT_EQ(pose.weights[0], 0.5f);
    EXPECT_FLOAT_EQ(pose.weights[1], 0.5f);
    scene::Bounds b = blended_extent(m, pose.weights);
    EXPECT_FLOAT_EQ(b.max.x, 0.5f);
    EXPECT_FLOAT_EQ(b.max.y, 0.5f);
}

TEST(MorphTargets, FramingCoversTheMorphedClip) {
    scene::Model m = scene::load_gltf(DATA + "morph_weights.gltf", {});
    // "linear" ends at weights (1, 0.5): the quad reaches x = 0.9, y = 0.5.
    scene::Bounds framed = scene::animated_bounds(m, {0});
    EXPECT_NEAR(framed.max.x, 0.9f, 1e-3f);
    EXPECT_NEAR(framed.max.y, 0.5f, 1e-3f);
    EXPECT_NEAR(framed.min.x, -0.1f, 1e-6f);
}

TEST(MorphTargets, DeltasBeyondTheByteLimitAreRejectedBeforeAllocating) {
    // 256 targets naming one accessor: 12,288 bytes of deltas from a 156-byte buffer.
    scene::LoadOptions options;
    options.limits.max_total_bytes = 16384;
    EXPECT_EQ(scene::load_gltf(DATA + "morph_256_targets.gltf", options).morphs[0].target_count, 256u);
    options.limits.max_total_bytes = 8192;
    try {
        scene::load_gltf(DATA + "morph_256_targets.gltf", options);
        FAIL() << "loaded";
    } catch (const base::InputError& e) {
        EXPECT_STREQ(e.what(), "morph_256_targets.gltf: meshes[0].primitives[0].targets: POSITION deltas of 256 "
                               "targets exceed the byte limit");
    }
}

} // namespace

#ifdef VKPHONG_CORPUS_DIR
namespace {

const std::string CORPUS = VKPHONG_CORPUS_DIR;

TEST(MorphTargets, CorpusSparseTargetsAreSubstituted) {
    // tinygltf's issue 280: one target, a sparse accessor without a bufferView moving 12 of the
    // cube's 24 vertices along +x (accessor max 0.015), all weights 0.
    scene::Model m =
        scene::load_gltf(CORPUS + "/valid/tinygltf_SparseMorphTargets-issue280/singleBlendshapeCube_sparse.glb", {});
    ASSERT_EQ(m.morphs.size(), 1u);
    size_t moved = 0;
    for (const glm::vec3& d : m.morphs[0].positions) {
        EXPECT_EQ(d.y, 0.0f);
        EXPECT_EQ(d.z, 0.0f);
        EXPECT_LE(d.x, 0.015f);
        moved += d.x > 0.0f ? 1 : 0;
    }
    EXPECT_EQ(moved, 12u);
    EXPECT_EQ(m.rig.rest_weights, std::vector<float>{0.0f});
}

TEST(MorphTargets, CorpusAnimatedMorphCubeHasAllThreeDeltas) {
    scene::Model m = scene::load_gltf(CORPUS + "/valid/assimp_AnimatedMorphCube/AnimatedMorphCube.gltf", {});
    ASSERT_EQ(m.morphs.size(), 1u);
    EXPECT_EQ(m.morphs[0].target_count, 2u);
    EXPECT_FALSE(m.morphs[0].positions.empty());
    EXPECT_FALSE(m.morphs[0].normals.empty());
    EXPECT_FALSE(m.morphs[0].tangents.empty());
    EXPECT_EQ(m.rig.rest_weights, (std::vector<float>{0.0f, 0.0f}));
}

} // namespace
#endif
