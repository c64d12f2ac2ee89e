// Shadows against geometry whose shadows are known exactly (tests/data/shadow_models, made by
// make_shadow_models.py): a camera straight above a floor, and for every pixel the floor point it
// sees, whether the caster lies between that point and the light. Pixels farther than 2 px from
// a shadow edge must be fully lit or fully shadowed in the `shadow` debug view; fully lit pixels
// must equal the unshadowed render byte for byte, shadowed ones the ambient term alone.
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "lighting_reference.h"
#include "offscreen_frames.h"

namespace {

constexpr uint32_t SIZE = 256;
constexpr int EDGE_PX = 2; // the issue's bound on how far a shadow edge may sit from its true place
const std::filesystem::path MODELS = std::filesystem::path(VKPHONG_SOURCE_DIR) / "tests/data/shadow_models";

enum class Seen { Lit, Shadow, Skip }; // Skip: not the floor, or not decided by this test

struct Frame {
    image::Rgba8Image image;
    scene::SceneConfig config;
};

// Renders a scene file of MODELS at t = 0 under validation (the counter must stay at 0), its
// shadows as --shadows `shadows` sets them (empty: as the file has them).
Frame render(const std::string& scene_file, scene::DebugView debug, const std::string& shadows) {
    test::Scene scene = test::load_scene(MODELS / scene_file);
    if (!shadows.empty())
        scene::apply_shadow_choice(scene.config, shadows);
    std::atomic<uint32_t> messages{0};
    Frame frame;
    {
        test::OffscreenFrames frames(scene, debug, {SIZE, SIZE}, messages);
        frame.image = frames.draw(scene.config, debug, 0.0);
    }
    EXPECT_EQ(messages.load(), 0u) << "the validation layer reported messages (see stderr)";
    frame.config = scene.config;
    return frame;
}

const uint8_t* pixel(const image::Rgba8Image& image, uint32_t x, uint32_t y) {
    return &image.pixels[(size_t(y) * image.width + x) * 4];
}

// Where the ray through image point (x, y) meets the floor (y = 0, |x|, |z| <= 10), if it does
// before `blocked` says it hit something else first.
std::optional<glm::dvec3> floor_point(const scene::SceneConfig& config, double x, double y,
                                      const std::function<bool(const lighting::Ray&)>& blocked) {
    const lighting::Ray ray = lighting::pixel_ray(config.camera, SIZE, SIZE, x, y);
    if (ray.direction.y >= 0.0 || blocked(ray))
        return std::nullopt;
    const glm::dvec3 point = ray.origin + ray.direction * (-ray.origin.y / ray.direction.y);
    if (std::abs(point.x) > 10.0 || std::abs(point.z) > 10.0)
        return std::nullopt;
    return point;
}

// A pixel is decided when the 5 x 5 grid of points within EDGE_PX of its centre all agree.
Seen decided(const std::function<Seen(double, double)>& classify, uint32_t x, uint32_t y) {
    const Seen centre = classify(x + 0.5, y + 0.5);
    for (int dy = -EDGE_PX; dy <= EDGE_PX; ++dy)
        for (int dx = -EDGE_PX; dx <= EDGE_PX; ++dx)
            if (classify(x + 0.5 + dx, y + 0.5 + dy) != centre)
                return Seen::Skip;
    return centre;
}

// Ray and axis-aligned box (slab test): does the segment from `from` to `to` cross the box?
bool segment_hits_box(glm::dvec3 from, glm::dvec3 to, glm::dvec3 low, glm::dvec3 high) {
    double enter = 0.0, leave = 1.0;
    const glm::dvec3 d = to - from;
    for (int i = 0; i < 3; ++i) {
        if (std::abs(d[i]) < 1e-12) {
            if (from[i] < low[i] || from[i] > high[i])
                return false;
            continue;
        }
        double t0 = (low[i] - from[i]) / d[i], t1 = (high[i] - from[i]) / d[i];
        if (t0 > t1)
            std::swap(t0, t1);
        enter = std::max(enter, t0);
        leave = std::min(leave, t1);
    }
    return enter <= leave;
}

// Checks the visibility channel (0 directional, 1 spot) of the `shadow` view against `classify`,
// and the lit image against the unshadowed one; returns how many pixels were in shadow.
int check_shadow(const std::string& scene_file, int channel, const std::function<Seen(double, double)>& classify,
                 const std::function<glm::dvec3(const scene::SceneConfig&)>& ambient_only) {
    const Frame view = render(scene_file, scene::DebugView::Shadow, "");
    const Frame lit = render(scene_file, scene::DebugView::None, "");
    const Frame unshadowed = render(scene_file, scene::DebugView::None, "off");
    int shadowed = 0, lit_pixels = 0, wrong = 0;
    const int ambient = lighting::srgb8(ambient_only(view.config).x);
    for (uint32_t y = 0; y < SIZE; ++y) {
        for (uint32_t x = 0; x < SIZE; ++x) {
            const Seen seen = decided(classify, x, y);
            if (seen == Seen::Skip)
                continue;
            const uint8_t visibility = pixel(view.image, x, y)[channel];
            const uint8_t* on = pixel(lit.image, x, y);
            const uint8_t* off = pixel(unshadowed.image, x, y);
            bool ok = true;
            if (seen == Seen::Lit) {
                ++lit_pixels;
                ok = visibility == 255 && on[0] == off[0] && on[1] == off[1] && on[2] == off[2];
            } else {
                ++shadowed;
                ok = visibility == 0 && std::abs(on[0] - ambient) <= 1;
            }
            if (!ok && ++wrong <= 5)
                ADD_FAILURE() << scene_file << ": pixel (" << x << ", " << y << ") should be "
                              << (seen == Seen::Lit ? "lit" : "in shadow") << ": visibility " << int(visibility)
                              << ", colour " << int(on[0]) << " (unshadowed " << int(off[0]) << ", ambient "
                              << ambient << ")";
        }
    }
    EXPECT_EQ(wrong, 0) << scene_file;
    EXPECT_GT(lit_pixels, int(SIZE * SIZE / 2)) << scene_file;
    return shadowed;
}

TEST(Shadows, DirectionalShadowOfAQuadIsItsProjectionAlongTheLight) {
    const scene::SceneConfig config = scene::parse_scene_file(MODELS / "quad_directional.json");
    const glm::dvec3 direction = glm::normalize(glm::dvec3(config.directional->direction));
    constexpr double QUAD_Y = 1.5, QUAD_HALF = 0.5;
    auto over_quad = [](glm::dvec3 p) { return std::abs(p.x) <= QUAD_HALF && std::abs(p.z) <= QUAD_HALF; };
    auto classify = [&](double x, double y) {
        auto hits_quad = [&](const lighting::Ray& ray) {
            return over_quad(ray.origin + ray.direction * ((QUAD_Y - ray.origin.y) / ray.direction.y));
        };
        const auto point = floor_point(config, x, y, hits_quad);
        if (!point)
            return Seen::Skip;
        // Back along the light's travel to the quad's height: is the quad there?
        return over_quad(*point - direction * (QUAD_Y / -direction.y)) ? Seen::Shadow : Seen::Lit;
    };
    auto ambient_only = [](const scene::SceneConfig& c) {
        scene::SceneConfig dark = c;
        dark.directional->diffuse = glm::vec3(0.0f);
        dark.directional->specular = glm::vec3(0.0f);
        return lighting::shade(dark, {glm::dvec3(0.0), glm::dvec3(0, 1, 0), glm::dvec3(1.0), glm::dvec3(0.04), 1.0});
    };
    EXPECT_GT(check_shadow("quad_directional.json", 0, classify, ambient_only), 500);
}

TEST(Shadows, SpotShadowOfAPoleIsWhereThePoleHidesTheLight) {
    const scene::SceneConfig config = scene::parse_scene_file(MODELS / "pole_spot.json");
    const glm::dvec3 light = glm::dvec3(config.spot->position);
    const glm::dvec3 low(-0.1, 0.0, -0.1), high(0.1, 2.0, 0.1);
    const lighting::SpotPose pose = lighting::spot_pose(config);
    auto classify = [&](double x, double y) {
        auto hits_pole = [&](const lighting::Ray& ray) {
            return segment_hits_box(ray.origin, ray.origin + ray.direction * 100.0, low, high);
        };
        const auto point = floor_point(config, x, y, hits_pole);
        // Inside the inner cone only: the shadow test is about visibility, not the cone's edge.
        if (!point || lighting::spot_cone(*config.spot, pose, *point) < 1.0)
            return Seen::Skip;
        return segment_hits_box(*point, light, low, high) ? Seen::Shadow : Seen::Lit;
    };
    auto ambient_only = [](const scene::SceneConfig&) { return glm::dvec3(0.0); }; // the spot's ambient is 0
    EXPECT_GT(check_shadow("pole_spot.json", 1, classify, ambient_only), 300);
}

// A point light at the centre of a room (walls facing in, half size 3) and six cubes (half size
// 0.25) 1.2 from it along the axes: each wall gets the central projection of one cube. Two
// cameras outside opposite corners see the room's inside through the near walls (culled: they
// face away from the camera), three walls each, so all six shadows are checked.
TEST(Shadows, PointLightCastsOneShadowOnEachWallOfARoom) {
    constexpr double ROOM = 3.0, CUBE = 0.25, CUBE_OFFSET = 1.2;
    std::vector<std::pair<glm::dvec3, glm::dvec3>> cubes;
    for (int axis = 0; axis < 3; ++axis)
        for (double sign : {1.0, -1.0}) {
            glm::dvec3 center(0.0);
            center[axis] = sign * CUBE_OFFSET;
            cubes.emplace_back(center - CUBE, center + CUBE);
        }
    auto hits_cube = [&](glm::dvec3 from, glm::dvec3 to) {
        return std::any_of(cubes.begin(), cubes.end(),
                           [&](const auto& c) { return segment_hits_box(from, to, c.first, c.second); });
    };
    std::array<int, 6> shadowed_on_wall{}; // per wall (+X, -X, +Y, -Y, +Z, -Z): decided shadow pixels
    for (const char* scene_file : {"point_box_a.json", "point_box_b.json"}) {
        const scene::SceneConfig config = scene::parse_scene_file(MODELS / scene_file);
        const glm::dvec3 light(config.points.at(0).position);
        // The wall a pixel's ray meets from inside (where it leaves the room), if no cube is in the way.
        auto wall_point = [&](double x, double y) -> std::optional<glm::dvec3> {
            const lighting::Ray ray = lighting::pixel_ray(config.camera, SIZE, SIZE, x, y);
            double leave = 1e30;
            for (int i = 0; i < 3; ++i)
                leave = std::min(leave, (std::copysign(ROOM, ray.direction[i]) - ray.origin[i]) / ray.direction[i]);
            const glm::dvec3 point = ray.origin + ray.direction * leave;
            const bool in_room = std::abs(point.x) <= ROOM + 1e-9 && std::abs(point.y) <= ROOM + 1e-9 &&
                                 std::abs(point.z) <= ROOM + 1e-9;
            if (leave <= 0.0 || !in_room || hits_cube(ray.origin, point))
                return std::nullopt;
            return point;
        };
        auto classify = [&](double x, double y) {
            const auto point = wall_point(x, y);
            if (!point)
                return Seen::Skip;
            return hits_cube(*point, light) ? Seen::Shadow : Seen::Lit;
        };
        auto ambient_only = [](const scene::SceneConfig& c) {
            scene::SceneConfig dark = c;
            dark.points[0].diffuse = glm::vec3(0.0f);
            // On the floor (away from the light: its direction must exist); constant attenuation.
            return lighting::shade(dark, {glm::dvec3(0, -ROOM, 0), glm::dvec3(0, 1, 0), glm::dvec3(1.0),
                                          glm::dvec3(0.04), 1.0});
        };
        check_shadow(scene_file, 0, classify, ambient_only);
        for (uint32_t y = 0; y < SIZE; ++y)
            for (uint32_t x = 0; x < SIZE; ++x)
                if (decided(classify, x, y) == Seen::Shadow) {
                    const glm::dvec3 p = *wall_point(x + 0.5, y + 0.5);
                    const glm::dvec3 a = glm::abs(p);
                    const int axis = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
                    ++shadowed_on_wall[size_t(axis * 2 + (p[axis] < 0.0 ? 1 : 0))];
                }
    }
    for (size_t wall = 0; wall < 6; ++wall)
        EXPECT_GT(shadowed_on_wall[wall], 200) << "wall " << wall << " shows too little of its shadow";
}

// A plane facing the lights casts on nothing but itself: no pixel may lose any light, straight on
// or at 80 degrees from the normal.
void expect_no_acne(const std::string& scene_file) {
    const Frame view = render(scene_file, scene::DebugView::Shadow, "");
    int dark = 0;
    for (uint32_t y = 0; y < SIZE; ++y)
        for (uint32_t x = 0; x < SIZE; ++x) {
            const uint8_t* p = pixel(view.image, x, y);
            if (p[0] != 255 || p[1] != 255)
                ++dark;
        }
    EXPECT_EQ(dark, 0) << scene_file << ": pixels with some light shadowed away";
}

TEST(Shadows, NoAcneAtNormalIncidence) {
    expect_no_acne("acne_normal.json");
}

TEST(Shadows, NoAcneAtGrazingIncidence) {
    expect_no_acne("acne_grazing.json");
}

struct MapUse {
    uint64_t renders = 0;
    uint32_t layers = 0; // of the directional and spot maps' image
};

// A still scene renders its maps once; a moving light re-renders its own map every frame. A model
// given beside the scene file is drawn with --shadows on.
MapUse map_use(const std::filesystem::path& scene_file, const std::initializer_list<double>& times,
               const std::filesystem::path& model = {}) {
    test::Scene scene = test::load_scene(scene_file, model);
    if (!model.empty())
        scene::apply_shadow_choice(scene.config, "on");
    std::atomic<uint32_t> messages{0};
    MapUse use;
    {
        test::OffscreenFrames frames(scene, scene::DebugView::None, {64, 64}, messages);
        for (double t : times)
            frames.draw(scene.config, scene::DebugView::None, t);
        const render::Renderer& renderer = frames.session().renderer();
        use = {renderer.shadow_map_renders(), renderer.shadow_map_layers()};
    }
    EXPECT_EQ(messages.load(), 0u) << "the validation layer reported messages (see stderr)";
    return use;
}

uint64_t map_renders(const std::filesystem::path& scene_file, const std::initializer_list<double>& times,
                     const std::filesystem::path& model = {}) {
    return map_use(scene_file, times, model).renders;
}

TEST(Shadows, StillSceneRendersItsMapsOnce) {
    const MapUse use = map_use(MODELS / "pole_spot.json", {0.0, 1.0, 2.0, 3.0});
    EXPECT_EQ(use.renders, 1u);
    EXPECT_EQ(use.layers, 2u); // its placed spot casts: the directional layer and the spot's
}

TEST(Shadows, CameraHeldFlashlightHasNoMap) {
    // The built-in scene: its flashlight follows the orbiting camera, so it casts nothing the
    // camera can see and has no map, not even an unused layer; the directional map does not
    // depend on the camera (1 render).
    const MapUse use = map_use({}, {0.0, 1.0, 2.0});
    EXPECT_EQ(use.renders, 1u);
    EXPECT_EQ(use.layers, 1u);
}

TEST(Shadows, AnimatedModelRerendersItsMapsOnlyWhenThePoseChanges) {
    // The directional light and the point light cast, two renders a pose (front.json's flashlight
    // is held at the camera: no map).
    const std::string data = std::string(VKPHONG_SOURCE_DIR) + "/tests/data/animation/";
    // A paused clock draws the same pose again: the maps stay.
    EXPECT_EQ(map_renders(data + "front.json", {0.5, 0.5, 0.5}, data + "translate_linear.gltf"), 2u);
    // A running clock moves the quad: both maps again each frame.
    EXPECT_EQ(map_renders(data + "front.json", {0.25, 0.5, 0.75}, data + "translate_linear.gltf"), 6u);
}

TEST(Shadows, OrbitingPointLightRerendersItsCubeEachFrame) {
    // The built-in scene with point shadows: the directional map once, the orbiting point
    // light's cube every frame.
    const auto file = std::filesystem::temp_directory_path() / ("vkphong-point-shadows-" + std::to_string(getpid()) + ".json");
    std::ofstream(file) << R"({ "version": 1, "shadows": { "point": true, "point_map_size": 64 } })";
    EXPECT_EQ(map_renders(file, {0.0, 1.0, 2.0}), 4u);
    EXPECT_EQ(map_renders(file, {1.0, 1.0, 1.0}), 2u); // a still frame renders each once
    std::filesystem::remove(file);
}

} // namespace
