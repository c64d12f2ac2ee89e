// The shared GLSL/C++ header: every uniform-block member glslang reflects from the compiled
// shaders must sit at the offset the C++ struct gives it, and every block must have its size.
#include <cstddef>
#include <cstdio>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "interface.h"
#include "scene/model.h"

namespace {

using namespace gpu;

// Reflection names (block instance.member) -> C++ offsets.
const std::map<std::string, size_t>& expected_offsets() {
    constexpr size_t lights = offsetof(PointLightsBlock, lights);
    constexpr size_t views = offsetof(ShadowBlock, views);
    static const std::map<std::string, size_t> offsets = {
        {"camera.view", offsetof(CameraBlock, view)},
        {"camera.projection", offsetof(CameraBlock, projection)},
        {"camera.position", offsetof(CameraBlock, position)},
        {"directional.direction", offsetof(DirectionalBlock, direction)},
        {"directional.ambient", offsetof(DirectionalBlock, ambient)},
        {"directional.diffuse", offsetof(DirectionalBlock, diffuse)},
        {"directional.specular", offsetof(DirectionalBlock, specular)},
        {"points.lights.position", lights + offsetof(PointLight, position)},
        {"points.lights.ambient", lights + offsetof(PointLight, ambient)},
        {"points.lights.diffuse", lights + offsetof(PointLight, diffuse)},
        {"points.lights.specular", lights + offsetof(PointLight, specular)},
        {"points.lights.attenuation", lights + offsetof(PointLight, attenuation)},
        {"spot.position", offsetof(SpotBlock, position)},
        {"spot.direction", offsetof(SpotBlock, direction)},
        {"spot.ambient", offsetof(SpotBlock, ambient)},
        {"spot.diffuse", offsetof(SpotBlock, diffuse)},
        {"spot.specular", offsetof(SpotBlock, specular)},
        {"spot.attenuation", offsetof(SpotBlock, attenuation)},
        {"spot.cone", offsetof(SpotBlock, cone)},
        {"material.diffuse_factor", offsetof(MaterialBlock, diffuse_factor)},
        {"material.specular_factor", offsetof(MaterialBlock, specular_factor)},
        {"material.emissive_factor", offsetof(MaterialBlock, emissive_factor)},
        {"material.glossiness_factor", offsetof(MaterialBlock, glossiness_factor)},
        {"material.normal_scale", offsetof(MaterialBlock, normal_scale)},
        {"material.alpha_cutoff", offsetof(MaterialBlock, alpha_cutoff)},
        {"material.metallic_factor", offsetof(MaterialBlock, metallic_factor)},
        {"material.roughness_factor", offsetof(MaterialBlock, roughness_factor)},
        {"material.shininess_override", offsetof(MaterialBlock, shininess_override)},
        {"material.shininess", offsetof(MaterialBlock, shininess)},
        {"material.occlusion_strength", offsetof(MaterialBlock, occlusion_strength)},
        {"material.specular_color", offsetof(MaterialBlock, specular_color)},
        {"material.uv_transform", offsetof(MaterialBlock, uv_transform)},
        {"shadow.views.view_projection", views + offsetof(ShadowView, view_projection)},
        {"shadow.views.texel", views + offsetof(ShadowView, texel)},
        {"shadow.pcf", offsetof(ShadowBlock, pcf)},
        {"shadow.points", offsetof(ShadowBlock, points)},
        {"shadow.point_map", offsetof(ShadowBlock, point_map)},
        {"draw.model", offsetof(DrawPush, model)},
        {"draw.normal_matrix", offsetof(DrawPush, normal_matrix)},
        {"cube.model", offsetof(CubePush, model)},
        {"cube.color", offsetof(CubePush, color)},
        // The skinning storage buffers (std430): scene::SkinVertex and the joint matrices.
        {"skin_vertices.joints", offsetof(scene::SkinVertex, joints)},
        {"skin_vertices.weights", offsetof(scene::SkinVertex, weights)},
        {"joint_matrices", 0},
    };
    return offsets;
}

const std::map<std::string, size_t> block_sizes = {
    {"CameraUbo", sizeof(CameraBlock)},      {"DirectionalUbo", sizeof(DirectionalBlock)},
    {"PointsUbo", sizeof(PointLightsBlock)}, {"SpotUbo", sizeof(SpotBlock)},
    {"MaterialUbo", sizeof(MaterialBlock)},  {"DrawPushBlock", sizeof(DrawPush)},
    {"CubePushBlock", sizeof(CubePush)},    {"ShadowUbo", sizeof(ShadowBlock)},
    {"SkinVertices", sizeof(scene::SkinVertex)}, {"JointMatrices", sizeof(glm::mat4)}};

std::string reflect(const std::string& shader) {
    std::string command = std::string(VKPHONG_GLSLANG) + " -V --target-env vulkan1.3 -q -o /dev/null -I" +
                          VKPHONG_SOURCE_DIR "/shaders_glsl " VKPHONG_SOURCE_DIR "/shaders_glsl/" + shader;
    std::string output;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe)
        return output;
    char buffer[4096];
    while (size_t n = fread(buffer, 1, sizeof(buffer), pipe))
        output.append(buffer, n);
    pclose(pipe);
    return output;
}

class InterfaceReflection : public ::testing::TestWithParam<const char*> {};

TEST_P(InterfaceReflection, OffsetsAndSizesMatchCpp) {
    std::string output = reflect(GetParam());
    static const std::regex member(R"(^([A-Za-z_]+\.[A-Za-z_.]+): offset (-?\d+),)");
    static const std::regex block(R"(^([A-Za-z_]+): offset -1, type ffffffff, size (\d+),)");
    int members = 0, blocks = 0;
    std::istringstream lines(output);
    for (std::string line; std::getline(lines, line);) {
        std::smatch m;
        if (std::regex_search(line, m, member)) {
            auto it = expected_offsets().find(m[1]);
            ASSERT_NE(it, expected_offsets().end()) << "member missing from the C++ table: " << m[1];
            EXPECT_EQ(std::stoul(m[2]), it->second) << m[1];
            ++members;
        } else if (std::regex_search(line, m, block)) {
            auto it = block_sizes.find(m[1]);
            ASSERT_NE(it, block_sizes.end()) << "block missing from the C++ table: " << m[1];
            EXPECT_EQ(std::stoul(m[2]), it->second) << m[1];
            ++blocks;
        }
    }
    EXPECT_GT(members, 0) << output;
    EXPECT_GT(blocks, 0) << output;
}

INSTANTIATE_TEST_SUITE_P(Shaders, InterfaceReflection,
                         ::testing::Values("phong.vert", "phong.frag", "light_cube.vert", "light_cube.frag"));

} // namespace
