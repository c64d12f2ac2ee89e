// sphere_reaches_cube_face: which of a point light's cube faces a caster's bounding sphere can
// cover (render/shadow_maps.cpp draws a primitive only into those faces).
#include <gtest/gtest.h>

#include "scene/config/shadow_config.h"

namespace scene {
namespace {

constexpr uint32_t POS_X = 0, NEG_X = 1, POS_Y = 2, NEG_Y = 3, POS_Z = 4, NEG_Z = 5;

TEST(SphereReachesCubeFace, ASphereOnAnAxisReachesOnlyThatAxisFace) {
    const glm::vec3 offset(0.0f, -5.0f, 0.0f); // below the light
    for (uint32_t face = 0; face < gpu::CUBE_FACES; ++face)
        EXPECT_EQ(sphere_reaches_cube_face(offset, 1.0f, face), face == NEG_Y) << "face " << face;
}

TEST(SphereReachesCubeFace, ASphereAcrossAFrustumEdgeReachesBothFaces) {
    // Centred on the plane x = z between +X and +Z, 3 units out: both faces see part of it.
    const glm::vec3 offset(3.0f, 0.0f, 3.0f);
    EXPECT_TRUE(sphere_reaches_cube_face(offset, 0.5f, POS_X));
    EXPECT_TRUE(sphere_reaches_cube_face(offset, 0.5f, POS_Z));
    EXPECT_FALSE(sphere_reaches_cube_face(offset, 0.5f, NEG_X));
    EXPECT_FALSE(sphere_reaches_cube_face(offset, 0.5f, NEG_Z));
    EXPECT_FALSE(sphere_reaches_cube_face(offset, 0.5f, POS_Y));
}

TEST(SphereReachesCubeFace, TheTestIsExactForASphereTouchingASidePlane) {
    // +X's side plane x = y has the unit normal (1, -1, 0) / sqrt 2; the centre (4, 6, 0) lies
    // sqrt 2 outside it, so a sphere of radius sqrt 2 just touches the face's frustum.
    const glm::vec3 offset(4.0f, 6.0f, 0.0f);
    EXPECT_TRUE(sphere_reaches_cube_face(offset, 1.415f, POS_X));
    EXPECT_FALSE(sphere_reaches_cube_face(offset, 1.413f, POS_X));
}

TEST(SphereReachesCubeFace, ASphereAroundTheLightReachesEveryFace) {
    for (uint32_t face = 0; face < gpu::CUBE_FACES; ++face)
        EXPECT_TRUE(sphere_reaches_cube_face(glm::vec3(0.5f, 0.2f, -0.1f), 1.0f, face)) << "face " << face;
}

} // namespace
} // namespace scene
