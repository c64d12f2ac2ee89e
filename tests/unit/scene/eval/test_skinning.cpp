// Skins (the glTF 2.0 spec's "Skins") on the CPU side: joint matrices, the loader's skin
// attributes and errors, and the bounds that frame a skinned model, on the generated strip of
// tests/data/skins (make_skin_cases.py) whose answers are worked out by hand there.
#include <cmath>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "base/input_error.h"
#include "scene/import/gltf/loader.h"
#include "scene/config/scene_config.h"
#include "scene/eval/skinning.h"

namespace {

const std::string DATA = std::string(VKPHONG_SOURCE_DIR) + "/tests/data/skins/";

std::string load_error(const std::string& file, const scene::LoadOptions& options = {}) {
    try {
        scene::load_gltf(DATA + file, options);
    } catch (const base::InputError& e) {
        return e.what();
    }
    return "(loaded)";
}

void expect_near(glm::vec3 actual, glm::vec3 expected, float tolerance = 1e-5f) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

TEST(Skinning, LoaderReadsTheSkinAndIgnoresTheMeshNodesTransform) {
    scene::Model m = scene::load_gltf(DATA + "strip.gltf", {});
    ASSERT_EQ(m.rig.skins.size(), 1u);
    const scene::Skin& skin = m.rig.skins[0];
    EXPECT_EQ(skin.name, "strip skin");
    EXPECT_EQ(skin.joints, (std::vector<uint32_t>{1, 2}));
    EXPECT_EQ(m.rig.joint_matrix_count, 2u);
    EXPECT_EQ(skin.inverse_bind[0], glm::translate(glm::mat4(1.0f), glm::vec3(0.5f, 0, 0)));
    ASSERT_EQ(m.draws.size(), 1u);
    EXPECT_EQ(m.draws[0].skin, 0);
    EXPECT_EQ(m.draws[0].world, glm::mat4(1.0f)); // not the node's (5, 5, 5)
    EXPECT_EQ(m.primitives[0].skin_influences, 4u);
    ASSERT_EQ(m.skin_vertices.size(), 8u);
    EXPECT_EQ(m.skin_vertices[5].joints[0], 1u);
    EXPECT_EQ(m.skin_vertices[5].weights[0], 1.0f); // normalised 255
    // At rest (the bind pose) every joint matrix is the identity: the strip is where it was modelled.
    expect_near(m.bounds.min, {-0.5f, -0.05f, 0});
    expect_near(m.bounds.max, {0.5f, 0.05f, 0});
    scene::Model normal_mapped = scene::load_gltf(DATA + "strip_normal_map.gltf", {});
    EXPECT_EQ(normal_mapped.primitives[0].skin_influences, 8u); // JOINTS_1 / WEIGHTS_1
}

TEST(Skinning, JointMatricesAreWorldTimesInverseBind) {
    scene::Model m = scene::load_gltf(DATA + "strip.gltf", {});
    scene::Pose pose;
    scene::evaluate_pose(m.rig, {0}, 1.0, pose); // the bone at 90 degrees about +Z
    ASSERT_EQ(pose.joint_matrices.size(), 2u);
    // Joint 0 does not move: world (-0.5, 0, 0) times its inverse (0.5, 0, 0).
    expect_near(glm::vec3(pose.joint_matrices[0] * glm::vec4(0.3f, 0.2f, 0.1f, 1.0f)), {0.3f, 0.2f, 0.1f});
    // The green half's far end (0.5, 0) turns about the origin to (0, 0.5).
    const glm::mat4* joints = pose.joint_matrices.data();
    expect_near(scene::skinned_position(m.skin_vertices[5], joints, m.vertices[5].position), {0.05f, 0.5f, 0});
    // A vertex half on each joint lands halfway between its two placements.
    scene::SkinVertex blend;
    blend.joints[0] = 0;
    blend.joints[1] = 1;
    blend.weights[0] = 0.5f;
    blend.weights[1] = 0.5f;
    expect_near(scene::skinned_position(blend, joints, {0.5f, 0, 0}), {0.25f, 0.25f, 0});
}

TEST(Skinning, FramingBoundsTheBentStrip) {
    scene::Model m = scene::load_gltf(DATA + "strip.gltf", {});
    scene::Bounds clip = scene::animated_bounds(m, {0});
    // Over the clip the green half sweeps up to y = 0.5 (and its corner to 0.5 * sqrt(1.01) on the way).
    EXPECT_NEAR(clip.max.y, std::sqrt(0.5f * 0.5f + 0.05f * 0.05f), 1e-3f);
    EXPECT_NEAR(clip.min.x, -0.5f, 1e-5f);
    EXPECT_NEAR(clip.max.x, std::sqrt(0.5f * 0.5f + 0.05f * 0.05f), 1e-3f); // the box's corner, turning
    EXPECT_GE(clip.max.y, 0.5f); // the pose at t = 1 is inside
}

TEST(Skinning, BadSkinInputFailsWithOneLine) {
    EXPECT_EQ(load_error("bad_joint_index.gltf"),
              "bad_joint_index.gltf: nodes[0].skin: mesh 0 uses joint 2, but skin 0 has 2 joints");
    EXPECT_EQ(load_error("bad_negative_weight.gltf"),
              "bad_negative_weight.gltf: meshes[0].primitives[0].attributes.WEIGHTS_0: vertex 0 has a negative weight");
    EXPECT_EQ(load_error("bad_nan_weight.gltf").find("bad_nan_weight.gltf: meshes[0].primitives[0].attributes.WEIGHTS_0: "),
              0u);
    EXPECT_EQ(load_error("bad_short_inverse_bind.gltf"),
              "bad_short_inverse_bind.gltf: skins[0].inverseBindMatrices: accessor 6 has 1 matrices for 2 joints");
    scene::LoadOptions one_joint;
    one_joint.limits.max_joints = 1;
    EXPECT_EQ(load_error("strip.gltf", one_joint), "strip.gltf: skins[0].joints: 2 joints is more than the limit of 1");
}

TEST(Skinning, WeightsThatDoNotSumToOneAreRenormalisedWithAWarning) {
    scene::Model m = scene::load_gltf(DATA + "weights_half.gltf", {});
    EXPECT_EQ(m.skin_vertices[0].weights[0], 1.0f);
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_EQ(m.warnings[0], "weights_half.gltf: meshes[0].primitives[0].attributes.WEIGHTS_0: 1 vertices' weights do "
                             "not sum to one; renormalised");
}

} // namespace
