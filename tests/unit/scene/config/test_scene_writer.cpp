// write_scene_json (the viewer's "Save scene"): what it writes reads back as the same configuration,
// bit for bit, with the model path relative to the file.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "scene/config/scene_config.h"

namespace scene {
namespace {

void expect_same(const Attenuation& a, const Attenuation& b) {
    EXPECT_EQ(a.constant, b.constant);
    EXPECT_EQ(a.linear, b.linear);
    EXPECT_EQ(a.quadratic, b.quadratic);
}

void expect_same(const std::optional<Orbit>& a, const std::optional<Orbit>& b) {
    ASSERT_EQ(a.has_value(), b.has_value());
    if (a) {
        EXPECT_EQ(a->radius, b->radius);
        EXPECT_EQ(a->height, b->height);
        EXPECT_EQ(a->speed, b->speed);
    }
}

// Values no default has, with fractions that a decimal printout could round.
SceneConfig edited() {
    SceneConfig config = default_scene_config();
    config.model = "/models/figure/figure.glb";
    config.background = {0.1f, 0.2f, 0.3f};
    config.camera.fov_deg = 37.3f;
    config.camera.near_plane = 0.013f;
    config.camera.far_plane = 77.7f;
    config.camera.target = {0.1f, 1.7f, -0.2f};
    config.camera.orbit = Orbit{3.3f, 1.1f, -0.25f};
    config.directional->direction = {0.3f, -0.9f, 0.1f};
    config.directional->diffuse = {0.9f, 0.5f, 0.2f};
    config.points.resize(2);
    config.points[0].orbit = Orbit{1.9f, 0.7f, 2.1f};
    config.points[0].orbit_center = {0.5f, 1.5f, -0.5f};
    config.points[0].attenuation = {1.0f, 0.045f, 0.0075f};
    config.points[1].position = {-1.0f, 2.0f, 0.25f};
    config.points[1].specular = {0.3f, 0.6f, 0.9f};
    config.spot->on = false;
    config.spot->cutoff_deg = 20.5f;
    config.spot->outer_cutoff_deg = 27.25f;
    config.shininess = 8.5f;
    config.shading = Shading::Pbr;
    config.environment = "/models/skies/noon.hdr";
    config.light_cubes = false;
    return config;
}

TEST(SceneWriter, ReadsBackAsTheSameConfiguration) {
    const SceneConfig config = edited();
    const std::string text = write_scene_json(config, "/models/scenes/saved.json");
    const SceneConfig back = parse_scene_json(text, "saved.json");
    EXPECT_EQ(back.model, std::filesystem::path("../figure/figure.glb"));
    EXPECT_EQ(back.background, config.background);
    EXPECT_TRUE(back.has_camera);
    EXPECT_TRUE(back.has_lights);
    EXPECT_EQ(back.camera.fov_deg, config.camera.fov_deg);
    EXPECT_EQ(back.camera.near_plane, config.camera.near_plane);
    EXPECT_EQ(back.camera.far_plane, config.camera.far_plane);
    EXPECT_EQ(back.camera.target, config.camera.target);
    expect_same(back.camera.orbit, config.camera.orbit);
    ASSERT_TRUE(back.directional);
    EXPECT_EQ(back.directional->direction, config.directional->direction);
    EXPECT_EQ(back.directional->diffuse, config.directional->diffuse);
    ASSERT_EQ(back.points.size(), 2u);
    for (size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(back.points[i].position, config.points[i].position);
        EXPECT_EQ(back.points[i].specular, config.points[i].specular);
        EXPECT_EQ(back.points[i].orbit_center, config.points[i].orbit_center);
        expect_same(back.points[i].orbit, config.points[i].orbit);
        expect_same(back.points[i].attenuation, config.points[i].attenuation);
    }
    ASSERT_TRUE(back.spot);
    EXPECT_FALSE(back.spot->on);
    EXPECT_EQ(back.spot->cutoff_deg, config.spot->cutoff_deg);
    EXPECT_EQ(back.spot->outer_cutoff_deg, config.spot->outer_cutoff_deg);
    EXPECT_EQ(back.shininess, config.shininess);
    EXPECT_EQ(back.shading, Shading::Pbr);
    EXPECT_EQ(back.environment, std::filesystem::path("../skies/noon.hdr"));
    EXPECT_FALSE(back.light_cubes);
    // Vectors are written on one line, as a person would.
    EXPECT_NE(text.find("\"background\": [0.1, 0.2, 0.3]"), std::string::npos) << text;
}

TEST(SceneWriter, SwitchedOffLightsStayOff) {
    SceneConfig config = default_scene_config();
    config.directional.reset();
    config.points.clear();
    config.spot.reset();
    const SceneConfig back = parse_scene_json(write_scene_json(config, "saved.json"), "saved.json");
    EXPECT_FALSE(back.directional);
    EXPECT_TRUE(back.points.empty());
    EXPECT_FALSE(back.spot);
    EXPECT_TRUE(back.model.empty());
}

} // namespace
} // namespace scene
