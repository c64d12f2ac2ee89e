// Skinned models drawn offscreen (tests/data/skins, made by make_skin_cases.py): the strip's
// green half, bent 90 degrees by its bone at t = 1, is where the joint matrix puts it (pixel
// centroid within 1 px of the projected position), and a normal-mapped strip's lighting turns
// with the bone (the debug normals view, where the tangent must turn with it too); a morphed
// strip is blended before it is skinned.
#include <array>
#include <cmath>
#include <string>

#include "front_view.h"

namespace {

class SkinnedStrip : public test::FrontView {
protected:
    void open(const std::string& model, scene::DebugView debug) { FrontView::open("skins/" + model, debug); }

    // The green (bone) half's pixels at `seconds` are centred on `world`.
    void expect_green_half_at(double seconds, glm::vec3 world) {
        expect_pixels_centred_at(
            drawn_at(seconds), [](const uint8_t* p) { return p[1] > 128 && p[0] < 64; }, world,
            "the green half at t = " + std::to_string(seconds));
    }

    // The colour of the pixel under a world-space point.
    std::array<int, 3> colour_at(const image::Rgba8Image& image, glm::vec3 world) const {
        Pixel p = projected(world);
        const uint8_t* c = &image.pixels[(size_t(p.y) * image.width + size_t(p.x)) * 4];
        return {c[0], c[1], c[2]};
    }
};

TEST_F(SkinnedStrip, BoneBends90DegreesAtOneSecond) {
    open("strip.gltf", scene::DebugView::Diffuse); // the vertex colours, whatever the lights
    expect_green_half_at(0.0, {0.25f, 0, 0});
    const float a = glm::radians(45.0f);
    expect_green_half_at(0.5, {0.25f * std::cos(a), 0.25f * std::sin(a), 0});
    expect_green_half_at(1.0, {0, 0.25f, 0});
}

TEST_F(SkinnedStrip, MorphTargetsBlendBeforeSkinning) {
    // The green half is the second primitive (its skin vertices do not start at vertex 0) and its
    // morph target moves it 0.1 along the bone before the bone turns it.
    open("strip_morphed.gltf", scene::DebugView::Diffuse);
    expect_green_half_at(0.0, {0.35f, 0, 0});
    expect_green_half_at(1.0, {0, 0.35f, 0});
}

TEST_F(SkinnedStrip, NormalMappedLightingTurnsWithTheBone) {
    open("strip_normal_map.gltf", scene::DebugView::Normals);
    // World normal (0.6, 0, 0.8) at rest, shown as n * 0.5 + 0.5 in bytes: (204, 128, 230).
    image::Rgba8Image rest = drawn_at(0.0);
    const std::array<int, 3> tilted_x{204, 128, 230};
    for (glm::vec3 point : {glm::vec3(-0.25f, 0, 0), glm::vec3(0.25f, 0, 0)}) {
        std::array<int, 3> c = colour_at(rest, point);
        for (int i = 0; i < 3; ++i)
            EXPECT_NEAR(c[i], tilted_x[i], 2) << "channel " << i;
    }
    // At t = 1 the bone has turned 90 degrees about +Z, the tangent with it: (0, 0.6, 0.8).
    image::Rgba8Image bent = drawn_at(1.0);
    std::array<int, 3> c = colour_at(bent, {0, 0.3f, 0});
    const std::array<int, 3> tilted_y{128, 204, 230};
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(c[i], tilted_y[i], 3) << "channel " << i;
    c = colour_at(bent, {-0.25f, 0, 0}); // the root half has not moved
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(c[i], tilted_x[i], 2) << "channel " << i;
}

} // namespace
