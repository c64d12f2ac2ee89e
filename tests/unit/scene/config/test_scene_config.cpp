// Scene file parsing (every error message, exactly), defaults, and adapting a scene to a model
// and to the command line.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "base/input_error.h"
#include "scene/eval/frame_state.h"
#include "scene/config/scene_config.h"

namespace scene {
namespace {

constexpr float EPS = 1e-5f;

void expect_near(const glm::vec3& actual, const glm::vec3& expected, float eps = EPS) {
    EXPECT_NEAR(actual.x, expected.x, eps);
    EXPECT_NEAR(actual.y, expected.y, eps);
    EXPECT_NEAR(actual.z, expected.z, eps);
}

// The InputError message `call` throws, or "(no error)".
template <class Call> std::string error_of_call(Call call) {
    try {
        call();
    } catch (const base::InputError& error) {
        return error.what();
    }
    return "(no error)";
}

std::string error_of(const std::string& text) {
    return error_of_call([&] { parse_scene_json(text, "scene.json"); });
}

float attenuation_at(const Attenuation& a, float d) {
    return 1.0f / (a.constant + a.linear * d + a.quadratic * d * d);
}

struct BadScene {
    std::string json;
    std::string message; // without the "scene.json: " prefix
};

std::string seventeen_points() {
    std::string points = "[{}";
    for (int i = 1; i < 17; ++i) {
        points += ",{}";
    }
    return R"({"points": )" + points + "]}";
}

TEST(SceneFile, EveryErrorHasItsExactMessage) {
    const std::vector<BadScene> cases = {
        {"[]", "expected an object, got array"},
        {"", "invalid JSON at line 1, column 1"},
        {R"({"a": 1,})", "invalid JSON at line 1, column 9"},
        {"{\n  \"version\": 1,\n  x\n}", "invalid JSON at line 3, column 3"},
        {R"({"version": 1e400})", "number out of range"},
        {R"({"versoin": 1})", "versoin: unknown key"},
        {R"({"version": 2})", "version: must be 1"},
        {R"({"version": "1"})", "version: expected a number, got string"},
        {R"({"model": 3})", "model: expected a string, got number"},
        {R"({"model": ""})", "model: must not be empty"},
        {R"({"background": [0.1, 0.1]})", "background: expected an array of 3 numbers"},
        {R"({"background": [0.1, "a", 0.1]})", "background: expected an array of 3 numbers"},
        {R"({"background": 0.1})", "background: expected an array of 3 numbers"},
        {R"({"background": [0.1, -1, 0.1]})", "background[1]: must be >= 0"},
        {R"({"background": [1e39, 0, 0]})", "background[0]: number out of range"},
        {R"({"camera": []})", "camera: expected an object, got array"},
        {R"({"camera": {"fov": 45}})", "camera.fov: unknown key"},
        {R"({"camera": {"fov_deg": 0}})", "camera.fov_deg: must be > 0 and < 180"},
        {R"({"camera": {"fov_deg": -5}})", "camera.fov_deg: must be > 0 and < 180"},
        {R"({"camera": {"fov_deg": 180}})", "camera.fov_deg: must be > 0 and < 180"},
        {R"({"camera": {"near": 0}})", "camera.near: must be > 0"},
        {R"({"camera": {"far": -1}})", "camera.far: must be > 0"},
        {R"({"camera": {"far": 0.05}})", "camera.far: must be > near"},
        {R"({"camera": {"near": 200}})", "camera.near: must be < far"},
        {R"({"camera": {"near": 2, "far": 2}})", "camera.far: must be > near"},
        {R"({"camera": {"position": [0, 0, 0]}})", "camera: position and target must differ"},
        {R"({"camera": {"position": [1, 2, 3], "target": [1, 2, 3]}})",
         "camera: position and target must differ"},
        {R"({"camera": {"target": [1, 2]}})", "camera.target: expected an array of 3 numbers"},
        {R"({"camera": {"orbit": {"radius": 0}}})", "camera.orbit.radius: must be > 0"},
        {R"({"camera": {"orbit": {"speed": true}}})", "camera.orbit.speed: expected a number, got boolean"},
        {R"({"camera": {"orbit": {"spin": 1}}})", "camera.orbit.spin: unknown key"},
        {R"({"camera": {"orbit": null}})", "camera.orbit: expected an object, got null"},
        {R"({"directional": 1})", "directional: expected an object, got number"},
        {R"({"directional": {"direction": [0, 0, 0]}})", "directional.direction: must not be zero"},
        {R"({"directional": {"diffuse": [0, 0, -0.5]}})", "directional.diffuse[2]: must be >= 0"},
        {R"({"directional": {"ambient": [0, 0, 0, 0]}})",
         "directional.ambient: expected an array of 3 numbers"},
        {R"({"points": {}})", "points: expected an array, got object"},
        {R"({"points": null})", "points: expected an array, got null"},
        {R"({"points": [{}, 3]})", "points[1]: expected an object, got number"},
        {R"({"points": [{}, {"linear": "x"}]})", "points[1].linear: expected a number, got string"},
        {R"({"points": [{"quadratic": -1}]})", "points[0].quadratic: must be >= 0"},
        {R"({"points": [{"constant": 0, "linear": 0, "quadratic": 0}]})",
         "points[0]: constant, linear and quadratic must not all be 0"},
        {R"({"points": [{"orbit": {"radius": -2}}]})", "points[0].orbit.radius: must be > 0"},
        {R"({"points": [{"colour": [1, 1, 1]}]})", "points[0].colour: unknown key"},
        {R"({"points": [{"specular": [1, 1, -1]}]})", "points[0].specular[2]: must be >= 0"},
        {seventeen_points(), "points: at most 16 point lights"},
        {R"({"spot": {"on": 1}})", "spot.on: expected a boolean, got number"},
        {R"({"spot": {"follow_camera": "yes"}})", "spot.follow_camera: expected a boolean, got string"},
        {R"({"spot": {"cutoff_deg": 20}})", "spot.cutoff_deg: must be <= outer_cutoff_deg"},
        {R"({"spot": {"outer_cutoff_deg": 10}})", "spot.outer_cutoff_deg: must be >= cutoff_deg"},
        {R"({"spot": {"cutoff_deg": 20, "outer_cutoff_deg": 18}})",
         "spot.outer_cutoff_deg: must be >= cutoff_deg"},
        {R"({"spot": {"outer_cutoff_deg": 90}})", "spot.outer_cutoff_deg: must be < 90"},
        {R"({"spot": {"outer_cutoff_deg": 0}})", "spot.outer_cutoff_deg: must be > 0"},
        {R"({"spot": {"cutoff_deg": -1}})", "spot.cutoff_deg: must be >= 0"},
        {R"({"spot": {"direction": [0, 0, 0]}})", "spot.direction: must not be zero"},
        {R"({"spot": {"linear": -0.1}})", "spot.linear: must be >= 0"},
        {R"({"spot": {"size": 1}})", "spot.size: unknown key"},
        {R"({"material": 32})", "material: expected an object, got number"},
        {R"({"material": {"shininess": 0}})", "material.shininess: must be > 0"},
        {R"({"material": {"shininess": "32"}})", "material.shininess: expected a number, got string"},
        {R"({"material": {"roughness": 1}})", "material.roughness: unknown key"},
        {R"({"shading": "gouraud"})", "shading: expected phong, blinn or pbr"},
        {R"({"shading": 1})", "shading: expected a string, got number"},
        {R"({"environment": ""})", "environment: must not be empty"},
        {R"({"environment": 1})", "environment: expected a string, got number"},
        {R"({"light_cubes": "no"})", "light_cubes: expected a boolean, got string"},
    };
    for (const BadScene& bad : cases) {
        EXPECT_EQ(error_of(bad.json), "scene.json: " + bad.message) << bad.json;
    }
}

TEST(SceneFile, DeepNestingIsRejectedWithoutCrashing) {
    const std::string deep = std::string(100000, '[') + std::string(100000, ']');
    EXPECT_EQ(error_of(deep), "scene.json: nested deeper than 64 levels");
    // 64 levels pass the scan and reach the schema; brackets inside strings do not count.
    EXPECT_EQ(error_of(std::string(64, '[') + std::string(64, ']')), "scene.json: expected an object, got array");
    EXPECT_EQ(error_of(R"({"model": ")" + std::string(100, '[') + R"(\"[", "x": 1})"),
              "scene.json: x: unknown key");
}

TEST(SceneFile, EmptyFileIsTheDefaultSceneWithSummaryValues) {
    const SceneConfig config = parse_scene_json("{}", "scene.json");
    EXPECT_FALSE(config.has_camera);
    EXPECT_FALSE(config.has_lights);
    EXPECT_TRUE(config.model.empty());
    expect_near(config.background, glm::vec3(0.1f));

    ASSERT_TRUE(config.directional);
    expect_near(config.directional->direction, {-0.2f, -1.0f, -0.3f});
    expect_near(config.directional->ambient, glm::vec3(0.05f));
    expect_near(config.directional->diffuse, glm::vec3(0.4f));
    expect_near(config.directional->specular, glm::vec3(0.5f));

    ASSERT_EQ(config.points.size(), 1u);
    const PointConfig& point = config.points[0];
    expect_near(point.ambient, glm::vec3(0.05f));
    expect_near(point.diffuse, glm::vec3(0.8f));
    expect_near(point.specular, glm::vec3(1.0f));
    EXPECT_FLOAT_EQ(point.attenuation.constant, 1.0f);
    EXPECT_FLOAT_EQ(point.attenuation.linear, 0.09f);
    EXPECT_FLOAT_EQ(point.attenuation.quadratic, 0.032f);
    ASSERT_TRUE(point.orbit);
    EXPECT_FLOAT_EQ(point.orbit->radius, 2.0f);
    EXPECT_FLOAT_EQ(point.orbit->height, 1.0f);
    EXPECT_FLOAT_EQ(point.orbit->speed, 1.0f);

    ASSERT_TRUE(config.spot);
    EXPECT_TRUE(config.spot->on);
    EXPECT_TRUE(config.spot->follow_camera);
    expect_near(config.spot->ambient, glm::vec3(0.0f));
    expect_near(config.spot->diffuse, glm::vec3(1.0f));
    expect_near(config.spot->specular, glm::vec3(1.0f));
    EXPECT_FLOAT_EQ(config.spot->attenuation.linear, 0.09f);
    EXPECT_FLOAT_EQ(config.spot->cutoff_deg, 12.5f);
    EXPECT_FLOAT_EQ(config.spot->outer_cutoff_deg, 15.0f);

    ASSERT_TRUE(config.camera.orbit);
    EXPECT_FLOAT_EQ(config.camera.orbit->radius, 5.0f);
    EXPECT_FLOAT_EQ(config.camera.orbit->height, 1.0f);
    EXPECT_FLOAT_EQ(config.camera.orbit->speed, 0.5f);
    EXPECT_FLOAT_EQ(config.camera.fov_deg, 45.0f);
    EXPECT_FALSE(config.shininess);
    EXPECT_EQ(config.shading, Shading::Phong);
    EXPECT_TRUE(config.light_cubes);
}

TEST(SceneFile, DesignExampleParses) {
    const SceneConfig config = parse_scene_json(R"({
      "version": 1, "model": "models/box.gltf", "background": [0.2, 0.3, 0.4],
      "camera": { "position": [0, 1, 5], "target": [0, 0.5, 0], "fov_deg": 60, "near": 0.5, "far": 50,
                  "orbit": { "radius": 4, "height": 2, "speed": 0.25 } },
      "directional": { "direction": [0, -1, 0], "ambient": [0.1, 0.1, 0.1], "diffuse": [0.5, 0.5, 0.5],
                       "specular": [0.6, 0.6, 0.6] },
      "points": [ { "position": [1, 2, 3], "constant": 1, "linear": 0.2, "quadratic": 0.1 },
                  { "diffuse": [1, 0, 0], "orbit": { "radius": 3, "height": 0.5, "speed": 2 } } ],
      "spot": { "on": false, "follow_camera": false, "position": [0, 5, 0], "direction": [0, -1, 0],
                "cutoff_deg": 20, "outer_cutoff_deg": 25 },
      "material": { "shininess": 64 }, "shading": "blinn", "light_cubes": false })",
                                                "scene.json");
    EXPECT_EQ(config.model, std::filesystem::path("models/box.gltf"));
    expect_near(config.background, {0.2f, 0.3f, 0.4f});
    EXPECT_TRUE(config.has_camera);
    EXPECT_TRUE(config.has_lights);
    expect_near(config.camera.target, {0.0f, 0.5f, 0.0f});
    EXPECT_FLOAT_EQ(config.camera.fov_deg, 60.0f);
    EXPECT_FLOAT_EQ(config.camera.near_plane, 0.5f);
    EXPECT_FLOAT_EQ(config.camera.far_plane, 50.0f);
    ASSERT_TRUE(config.camera.orbit);
    EXPECT_FLOAT_EQ(config.camera.orbit->speed, 0.25f);
    expect_near(config.directional->diffuse, glm::vec3(0.5f));
    ASSERT_EQ(config.points.size(), 2u);
    expect_near(config.points[0].position, {1.0f, 2.0f, 3.0f});
    EXPECT_FALSE(config.points[0].orbit);
    EXPECT_FLOAT_EQ(config.points[0].attenuation.linear, 0.2f);
    expect_near(config.points[1].diffuse, {1.0f, 0.0f, 0.0f});
    expect_near(config.points[1].specular, glm::vec3(1.0f)); // unset keys keep the reference values
    ASSERT_TRUE(config.points[1].orbit);
    EXPECT_FLOAT_EQ(config.points[1].orbit->height, 0.5f);
    EXPECT_FLOAT_EQ(config.points[1].orbit->radius, 3.0f);
    EXPECT_FALSE(config.spot->on);
    EXPECT_FALSE(config.spot->follow_camera);
    EXPECT_FLOAT_EQ(config.spot->outer_cutoff_deg, 25.0f);
    EXPECT_EQ(config.shininess, 64.0f);
    EXPECT_EQ(config.shading, Shading::Blinn);
    EXPECT_FALSE(config.light_cubes);
}

TEST(SceneFile, EveryShadingNameParsesAndNamesItself) {
    for (int i = 0; i < SHADING_COUNT; ++i) {
        const Shading shading = static_cast<Shading>(i);
        const std::string json = std::string(R"({"shading": ")") + shading_name(shading) + "\"}";
        EXPECT_EQ(parse_scene_json(json, "scene.json").shading, shading) << json;
    }
    EXPECT_EQ(parse_scene_json(R"({"shading": "pbr"})", "scene.json").shading, Shading::Pbr);
    EXPECT_FALSE(parse_shading_name("PBR")) << "names are lower case, as written in the docs";
}

TEST(SceneFile, NullAndEmptySwitchLightKindsOff) {
    const SceneConfig config =
        parse_scene_json(R"({"directional": null, "points": [], "spot": null})", "scene.json");
    EXPECT_FALSE(config.directional);
    EXPECT_TRUE(config.points.empty());
    EXPECT_FALSE(config.spot);
    EXPECT_TRUE(config.has_lights);
}

TEST(SceneFile, OrbitKeysLeftOutTakeTheDefaultOrbits) {
    const SceneConfig config = parse_scene_json(
        R"({"camera": {"orbit": {"radius": 7}}, "points": [{"orbit": {"height": 3}}]})", "scene.json");
    EXPECT_FLOAT_EQ(config.camera.orbit->radius, 7.0f);
    EXPECT_FLOAT_EQ(config.camera.orbit->height, DEFAULT_CAMERA_ORBIT.height);
    EXPECT_FLOAT_EQ(config.camera.orbit->speed, DEFAULT_CAMERA_ORBIT.speed);
    EXPECT_FLOAT_EQ(config.points[0].orbit->radius, DEFAULT_LIGHT_ORBIT.radius);
    EXPECT_FLOAT_EQ(config.points[0].orbit->height, 3.0f);
    EXPECT_FLOAT_EQ(config.points[0].orbit->speed, DEFAULT_LIGHT_ORBIT.speed);
}

TEST(SceneFile, GivenObjectsStartFromTheirDefaults) {
    const SceneConfig config = parse_scene_json(R"({"camera": {"fov_deg": 30}, "spot": {}})", "scene.json");
    EXPECT_TRUE(config.has_camera);
    EXPECT_TRUE(config.has_lights);
    EXPECT_FALSE(config.camera.orbit); // a given camera is fixed unless it says "orbit"
    expect_near(config.camera.position, {0.0f, 1.0f, 5.0f});
    EXPECT_TRUE(config.directional); // kinds the file does not name keep the default scene's
    EXPECT_EQ(config.points.size(), 1u);
    EXPECT_TRUE(config.spot->follow_camera);
}

class SceneFileOnDisk : public testing::Test {
protected:
    // One folder per test: CTest runs the tests of this fixture in parallel processes.
    std::filesystem::path dir =
        std::filesystem::path(testing::TempDir()) /
        ("vkphong_scene_file_" + std::string(testing::UnitTest::GetInstance()->current_test_info()->name()));
    void SetUp() override { std::filesystem::create_directories(dir / "scenes"); }
    void TearDown() override { std::filesystem::remove_all(dir); }
    std::filesystem::path write(const std::string& text) {
        const std::filesystem::path file = dir / "scenes" / "a.json";
        std::ofstream(file) << text;
        return file;
    }
};

TEST_F(SceneFileOnDisk, ModelIsRelativeToTheSceneFile) {
    const SceneConfig config = parse_scene_file(write(R"({"model": "m/box.gltf"})"));
    EXPECT_EQ(config.model, dir / "scenes" / "m" / "box.gltf");
    EXPECT_EQ(parse_scene_file(write(R"({"model": "/abs/box.gltf"})")).model,
              std::filesystem::path("/abs/box.gltf"));
    EXPECT_TRUE(parse_scene_file(write("{}")).model.empty());
}

TEST_F(SceneFileOnDisk, MessagesNameTheFileAsGiven) {
    const std::filesystem::path file = write(R"({"points": [{}, {"linear": "x"}]})");
    EXPECT_EQ(error_of_call([&] { parse_scene_file(file); }),
              file.string() + ": points[1].linear: expected a number, got string");
    const std::filesystem::path missing = dir / "missing.json";
    EXPECT_EQ(error_of_call([&] { parse_scene_file(missing); }), missing.string() + ": cannot open file");
    EXPECT_EQ(error_of_call([&] { parse_scene_file(dir); }), dir.string() + ": cannot open file");
}

Model cube_model(const glm::vec3& min, const glm::vec3& max) {
    Model model;
    model.bounds = {min, max};
    return model;
}

// Whether every corner of the bounds is inside the view volume at time t.
bool bounds_in_view(const SceneConfig& config, const Bounds& bounds, float seconds, float aspect) {
    const CameraConfig& camera = config.camera;
    const float angle = camera.orbit->speed * seconds;
    const glm::vec3 eye =
        camera.target + glm::vec3(std::sin(angle) * camera.orbit->radius, camera.orbit->height,
                                  std::cos(angle) * camera.orbit->radius);
    const glm::mat4 clip =
        glm::perspective(glm::radians(camera.fov_deg), aspect, camera.near_plane, camera.far_plane) *
        glm::lookAt(eye, camera.target, glm::vec3(0.0f, 1.0f, 0.0f));
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p((corner & 1) ? bounds.max.x : bounds.min.x,
                          (corner & 2) ? bounds.max.y : bounds.min.y,
                          (corner & 4) ? bounds.max.z : bounds.min.z);
        const glm::vec4 c = clip * glm::vec4(p, 1.0f);
        const glm::vec3 ndc = glm::vec3(c) / c.w;
        if (c.w <= 0.0f || std::abs(ndc.x) > 1.0f || std::abs(ndc.y) > 1.0f || ndc.z < 0.0f || ndc.z > 1.0f) {
            return false;
        }
    }
    return true;
}

// The screen rectangle (NDC x0, y0, x1, y1) of points seen by the camera at t = 0.
glm::vec4 screen_rect(const SceneConfig& config, const std::vector<glm::vec3>& points) {
    FrameState frame = evaluate_frame(config, 0.0f, 16.0f / 9.0f, DebugView::None);
    glm::vec4 rect{1e9f, 1e9f, -1e9f, -1e9f};
    for (const glm::vec3& p : points) {
        glm::vec4 clip = frame.camera.projection * frame.camera.view * glm::vec4(p, 1.0f);
        glm::vec2 ndc = glm::vec2(clip) / clip.w;
        rect = {std::min(rect.x, ndc.x), std::min(rect.y, ndc.y), std::max(rect.z, ndc.x), std::max(rect.w, ndc.y)};
    }
    return rect;
}

std::vector<glm::vec3> box_corners(const glm::vec3& min, const glm::vec3& max) {
    std::vector<glm::vec3> corners;
    for (int i = 0; i < 8; ++i)
        corners.push_back({i & 1 ? max.x : min.x, i & 2 ? max.y : min.y, i & 4 ? max.z : min.z});
    return corners;
}

// Tall (a standing figure), flat (a floor), tiny and reference-sized models: at the default camera
// and t = 0 the light cube's screen rectangle does not touch the model's, and the cube's size
// follows the model's.
TEST(SceneFit, LightCubeClearsModelAtTimeZero) {
    const std::pair<glm::vec3, glm::vec3> models[] = {
        {{-0.25f, 0.0f, -0.15f}, {0.25f, 1.8f, 0.15f}}, // standing figure, 1.8 tall
        {{-5.0f, 0.0f, -5.0f}, {5.0f, 0.05f, 5.0f}},   // floor
        {{-0.005f, -0.005f, -0.005f}, {0.005f, 0.005f, 0.005f}}, // 1 cm cube
        {{-1.0f, -1.0f, -1.0f}, {1.0f, 1.0f, 1.0f}},
        {{10.0f, 20.0f, 30.0f}, {12.0f, 21.0f, 30.5f}}, // away from the origin
    };
    for (const auto& [min, max] : models) {
        SCOPED_TRACE(testing::Message() << "bounds " << min.x << "," << min.y << "," << min.z << " .. " << max.x
                                        << "," << max.y << "," << max.z);
        const Model model = cube_model(min, max);
        SceneConfig config = default_scene_config();
        fit_to_model(config, model);
        const float r = model.bounds.radius();
        EXPECT_NEAR(config.light_cube_size, 0.2f * r / (5.0f / 3.0f), 1e-6f);
        ASSERT_EQ(config.points.size(), 1u);
        const glm::vec3 light = evaluate_frame(config, 0.0f, 1.0f, DebugView::None).points.lights[0].position;
        const float h = config.light_cube_size / 2;
        const glm::vec4 cube = screen_rect(config, box_corners(light - h, light + h));
        const glm::vec4 body = screen_rect(config, box_corners(min, max));
        const bool overlap = cube.x < body.z && body.x < cube.z && cube.y < body.w && body.y < cube.w;
        EXPECT_FALSE(overlap) << "cube " << cube.x << "," << cube.y << " .. " << cube.z << "," << cube.w << "; model "
                              << body.x << "," << body.y << " .. " << body.z << "," << body.w;
        // Above the model (Vulkan NDC: y down); at t = 0 it may be above the top of the image too,
        // since the model fills the view's height.
        EXPECT_LT(cube.w, body.y);
    }
}

TEST(SceneFit, FramesAHundredUnitModel) {
    const Model model = cube_model({-50.0f, 0.0f, -50.0f}, {50.0f, 100.0f, 50.0f});
    SceneConfig config = default_scene_config();
    fit_to_model(config, model);
    const float r = model.bounds.radius();
    expect_near(config.camera.target, {0.0f, 50.0f, 0.0f});
    ASSERT_TRUE(config.camera.orbit);
    EXPECT_FLOAT_EQ(config.camera.orbit->speed, 0.5f);
    EXPECT_GT(config.camera.orbit->radius, r);
    for (float t = 0.0f; t < 13.0f; t += 0.5f) {
        EXPECT_TRUE(bounds_in_view(config, model.bounds, t, 16.0f / 9.0f)) << "t = " << t;
        EXPECT_TRUE(bounds_in_view(config, model.bounds, t, 1.0f)) << "t = " << t;
    }
    // The default light orbits the model's centre at 1.2 r, and fades as the reference light does
    // at its radius of 2. The reference height, 0.6 r, would put its cube over the model at t = 0:
    // it is raised in steps of 0.1 r, here four.
    ASSERT_EQ(config.points.size(), 1u);
    const PointConfig& point = config.points[0];
    expect_near(point.orbit_center, {0.0f, 50.0f, 0.0f});
    EXPECT_NEAR(point.orbit->radius, 1.2f * r, 1e-3f);
    EXPECT_NEAR(point.orbit->height, 1.0f * r, 1e-3f);
    EXPECT_NEAR(attenuation_at(point.attenuation, point.orbit->radius), attenuation_at(Attenuation{}, 2.0f),
                1e-5f);
    EXPECT_NEAR(config.spot->attenuation.linear, 0.09f * 2.0f / (1.2f * r), 1e-6f);
}

TEST(SceneFit, ReferenceSizedModelKeepsTheReferenceScene) {
    SceneConfig config = default_scene_config();
    fit_to_model(config, cube_model(glm::vec3(-5.0f / 3.0f / std::sqrt(3.0f)),
                                    glm::vec3(5.0f / 3.0f / std::sqrt(3.0f))));
    EXPECT_NEAR(config.points[0].orbit->radius, 2.0f, 1e-5f);
    EXPECT_NEAR(config.points[0].attenuation.linear, 0.09f, 1e-6f);
    EXPECT_NEAR(config.camera.near_plane, 0.1f, 1e-6f);
    EXPECT_NEAR(std::hypot(config.camera.orbit->radius, config.camera.orbit->height), 5.0f, 0.05f);
}

TEST(SceneFit, EmptyModelGetsAFiniteCamera) {
    SceneConfig config = default_scene_config();
    fit_to_model(config, Model{});
    EXPECT_TRUE(std::isfinite(config.camera.orbit->radius));
    EXPECT_GT(config.camera.orbit->radius, 0.0f);
    EXPECT_GT(config.camera.far_plane, config.camera.near_plane);
    EXPECT_GT(config.camera.near_plane, 0.0f);
}

TEST(SceneFit, FileSettingsAreKept) {
    SceneConfig config = parse_scene_json(R"({"camera": {"position": [0, 0, 9]}, "points": [{}]})", "s.json");
    Model model = cube_model(glm::vec3(-50.0f), glm::vec3(50.0f));
    model.lights.push_back(Light{});
    fit_to_model(config, model);
    expect_near(config.camera.position, {0.0f, 0.0f, 9.0f});
    EXPECT_FALSE(config.camera.orbit);
    ASSERT_EQ(config.points.size(), 1u);
    expect_near(config.points[0].position, {1.2f, 1.0f, 2.0f});
    EXPECT_FLOAT_EQ(config.points[0].attenuation.linear, 0.09f);
}

Light light_of(LightType type, const glm::vec3& color, const glm::vec3& position,
               const glm::vec3& direction) {
    Light light;
    light.type = type;
    light.color = color;
    light.position = position;
    light.direction = direction;
    return light;
}

TEST(SceneFit, ModelLightsReplaceTheDefaults) {
    Model model = cube_model(glm::vec3(-1.0f), glm::vec3(1.0f));
    Light sun = light_of(LightType::Directional, glm::vec3(2.0f), {}, {0.0f, -1.0f, 0.0f});
    Light lamp = light_of(LightType::Point, {1.0f, 0.5f, 0.0f}, {3.0f, 4.0f, 5.0f}, {});
    lamp.range = 10.0f;
    Light bulb = light_of(LightType::Point, glm::vec3(1.0f), {0.0f, 1.0f, 0.0f}, {});
    Light torch = light_of(LightType::Spot, glm::vec3(5.0f), {0.0f, 3.0f, 0.0f}, {0.0f, -1.0f, 0.0f});
    torch.inner_cone_deg = 10.0f;
    torch.outer_cone_deg = 30.0f;
    model.lights = {sun, lamp, bulb, torch};

    SceneConfig config = default_scene_config();
    fit_to_model(config, model);
    ASSERT_TRUE(config.directional);
    expect_near(config.directional->direction, {0.0f, -1.0f, 0.0f});
    expect_near(config.directional->ambient, glm::vec3(0.1f));
    expect_near(config.directional->diffuse, glm::vec3(2.0f));
    expect_near(config.directional->specular, glm::vec3(2.0f));

    ASSERT_EQ(config.points.size(), 2u);
    expect_near(config.points[0].position, {3.0f, 4.0f, 5.0f});
    EXPECT_FALSE(config.points[0].orbit);
    expect_near(config.points[0].diffuse, {1.0f, 0.5f, 0.0f});
    EXPECT_FLOAT_EQ(config.points[0].attenuation.constant, 1.0f);
    EXPECT_NEAR(attenuation_at(config.points[0].attenuation, 10.0f), 0.01f, 1e-5f);
    // No range: glTF's inverse square, kept finite at the light.
    EXPECT_FLOAT_EQ(config.points[1].attenuation.linear, 0.0f);
    EXPECT_FLOAT_EQ(config.points[1].attenuation.quadratic, 1.0f);

    ASSERT_TRUE(config.spot);
    EXPECT_FALSE(config.spot->follow_camera);
    expect_near(config.spot->position, {0.0f, 3.0f, 0.0f});
    expect_near(config.spot->ambient, glm::vec3(0.0f));
    expect_near(config.spot->diffuse, glm::vec3(5.0f));
    EXPECT_FLOAT_EQ(config.spot->cutoff_deg, 10.0f);
    EXPECT_FLOAT_EQ(config.spot->outer_cutoff_deg, 30.0f);
}

TEST(SceneFit, FlashlightStaysWhenTheModelHasNoSpot) {
    Model model = cube_model(glm::vec3(-1.0f), glm::vec3(1.0f));
    model.lights.push_back(light_of(LightType::Point, glm::vec3(1.0f), {}, {}));
    SceneConfig config = default_scene_config();
    fit_to_model(config, model);
    EXPECT_FALSE(config.directional);
    ASSERT_TRUE(config.spot);
    EXPECT_TRUE(config.spot->follow_camera);
    EXPECT_EQ(config.points.size(), 1u);
}

TEST(SceneLightFilter, KeepsOnlyTheNamedKinds) {
    SceneConfig config = default_scene_config();
    apply_light_filter(config, "dir,spot");
    EXPECT_TRUE(config.directional);
    EXPECT_TRUE(config.points.empty());
    EXPECT_TRUE(config.spot);

    config = default_scene_config();
    apply_light_filter(config, "point");
    EXPECT_FALSE(config.directional);
    EXPECT_EQ(config.points.size(), 1u);
    EXPECT_FALSE(config.spot);
}

TEST(SceneLightFilter, UnknownKindIsAnError) {
    const auto message = [](const std::string& list) {
        SceneConfig config = default_scene_config();
        return error_of_call([&] { apply_light_filter(config, list); });
    };
    EXPECT_EQ(message("dir,foo"), "--lights: unknown light kind 'foo' (expected dir, point, spot)");
    EXPECT_EQ(message("dir,,spot"), "--lights: unknown light kind '' (expected dir, point, spot)");
    EXPECT_EQ(message(""), "--lights: unknown light kind '' (expected dir, point, spot)");
}

TEST(SceneShadowChoice, OnCastsFromEveryKindAndKeepsTheBlocksSizes) {
    SceneConfig config = default_scene_config();
    config.shadows = ShadowConfig{};
    config.shadows->point = false;
    config.shadows->map_size = 512;
    apply_shadow_choice(config, "on");
    ASSERT_TRUE(config.shadows);
    EXPECT_TRUE(config.shadows->directional);
    EXPECT_TRUE(config.shadows->spot);
    EXPECT_TRUE(config.shadows->point);
    EXPECT_EQ(config.shadows->map_size, 512u);

    config.shadows.reset();
    apply_shadow_choice(config, "on"); // no block: its defaults, every kind casting
    ASSERT_TRUE(config.shadows);
    EXPECT_TRUE(config.shadows->point);
    EXPECT_EQ(config.shadows->map_size, ShadowConfig{}.map_size);
}

TEST(SceneShadowChoice, AListCastsFromThoseKindsOnlyAndOffRemovesTheBlock) {
    SceneConfig config = default_scene_config();
    apply_shadow_choice(config, "point,spot");
    ASSERT_TRUE(config.shadows);
    EXPECT_FALSE(config.shadows->directional);
    EXPECT_TRUE(config.shadows->spot);
    EXPECT_TRUE(config.shadows->point);
    apply_shadow_choice(config, "dir");
    EXPECT_TRUE(config.shadows->directional);
    EXPECT_FALSE(config.shadows->spot);
    EXPECT_FALSE(config.shadows->point);
    apply_shadow_choice(config, "off");
    EXPECT_FALSE(config.shadows);
    EXPECT_EQ(error_of_call([&] { apply_shadow_choice(config, "dir,sun"); }),
              "--shadows: unknown light kind 'sun' (expected dir, point, spot)");
}

TEST(SceneShadowChoice, ABlockCastsFromEveryKindByDefault) {
    const ShadowConfig block;
    EXPECT_TRUE(block.directional);
    EXPECT_TRUE(block.spot);
    EXPECT_TRUE(block.point);
}

TEST(SceneModelCamera, UsesTheGltfCamera) {
    Model model = cube_model(glm::vec3(-1.0f), glm::vec3(1.0f));
    Camera camera;
    // Turned 90 degrees about +Y, so its -Z looks along -X.
    camera.world = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(1.0f, 2.0f, 3.0f)),
                               glm::radians(90.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    camera.yfov_deg = 30.0f;
    camera.znear = 0.5f;
    camera.zfar = 0.0f; // infinite
    model.cameras.push_back(camera);

    SceneConfig config = default_scene_config();
    use_model_camera(config, model, 0);
    EXPECT_TRUE(config.has_camera);
    EXPECT_FALSE(config.camera.orbit);
    expect_near(config.camera.position, {1.0f, 2.0f, 3.0f});
    expect_near(config.camera.target, {0.0f, 2.0f, 3.0f});
    expect_near(config.camera.up, {0.0f, 1.0f, 0.0f});
    EXPECT_FLOAT_EQ(config.camera.fov_deg, 30.0f);
    EXPECT_FLOAT_EQ(config.camera.near_plane, 0.5f);
    EXPECT_GE(config.camera.far_plane, 500.0f);

    fit_to_model(config, model); // a chosen camera is not reframed
    expect_near(config.camera.position, {1.0f, 2.0f, 3.0f});
}

TEST(SceneModelCamera, OutOfRangeIsAnError) {
    Model model;
    SceneConfig config = default_scene_config();
    const auto message = [&](uint32_t index) {
        return error_of_call([&] { use_model_camera(config, model, index); });
    };
    EXPECT_EQ(message(0), "--camera: model has 0 cameras");
    model.cameras.emplace_back();
    EXPECT_EQ(message(1), "--camera: model has 1 camera");
    model.cameras.emplace_back();
    EXPECT_EQ(message(7), "--camera: model has 2 cameras");
}

} // namespace
} // namespace scene
