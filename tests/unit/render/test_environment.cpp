// The image-based light (docs/lighting.md, "Image-based light"): a white furnace. A white, rough
// dielectric sphere in a uniform white environment of radiance 1 shows at each pixel the BRDF's
// directional albedo for that pixel's N.V, which the test integrates numerically on the CPU: the
// split-sum maps must neither add light nor lose more than the BRDF itself does.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <fstream>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/hdr_file.h"
#include "lighting_quad.h"
#include "offscreen_frames.h"
#include "scene/import/gltf/loader.h"

namespace {

constexpr double PI = std::numbers::pi;
constexpr uint32_t SIZE = 96;
constexpr double RADIUS = 1.0;
// 16-bit maps, a 256-sample table, a 64x32 irradiance sum and the sphere's facets: 4 codes.
constexpr int TOLERANCE = 4;

// A Radiance file of constant radiance 1: RGBE (128, 128, 128, 129) is 128 * 2^(129 - 136) = 1.
void write_white_hdr(const std::filesystem::path& file) {
    std::ofstream out(file, std::ios::binary);
    out << "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 16 +X 32\n";
    for (int i = 0; i < 16 * 32; ++i) {
        out.write("\x80\x80\x80\x81", 4);
    }
}

// A UV sphere of radius 1 at the origin with exact normals and a white material of the given
// metallic and roughness, written as a glTF file with its buffer in a data URI.
std::filesystem::path write_sphere(const std::filesystem::path& dir, double metallic, double roughness) {
    constexpr int RINGS = 96, SEGMENTS = 192;
    std::vector<float> vertices; // position, normal
    std::vector<uint32_t> indices;
    for (int r = 0; r <= RINGS; ++r) {
        const double theta = PI * r / RINGS;
        for (int s = 0; s <= SEGMENTS; ++s) {
            const double phi = 2.0 * PI * s / SEGMENTS;
            const float n[3] = {float(std::sin(theta) * std::cos(phi)), float(std::cos(theta)),
                                float(-std::sin(theta) * std::sin(phi))};
            vertices.insert(vertices.end(), {n[0], n[1], n[2], n[0], n[1], n[2]});
        }
    }
    for (int r = 0; r < RINGS; ++r) {
        for (int s = 0; s < SEGMENTS; ++s) {
            const uint32_t a = uint32_t(r * (SEGMENTS + 1) + s), b = a + SEGMENTS + 1;
            indices.insert(indices.end(), {a, b, a + 1, a + 1, b, b + 1});
        }
    }
    std::vector<uint8_t> bytes(vertices.size() * 4 + indices.size() * 4);
    std::memcpy(bytes.data(), vertices.data(), vertices.size() * 4);
    std::memcpy(bytes.data() + vertices.size() * 4, indices.data(), indices.size() * 4);
    std::ofstream(dir / "sphere.bin", std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    using nlohmann::json;
    const size_t vertex_count = vertices.size() / 6, vertex_bytes = vertices.size() * 4;
    const json gltf = {
        {"asset", {{"version", "2.0"}}},
        {"scene", 0},
        {"scenes", {{{"nodes", {0}}}}},
        {"nodes", {{{"mesh", 0}}}},
        {"meshes",
         {{{"primitives",
            {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}}, {"indices", 2}, {"material", 0}}}}}}},
        {"materials",
         {{{"pbrMetallicRoughness",
            {{"baseColorFactor", {1, 1, 1, 1}},
             {"metallicFactor", metallic},
             {"roughnessFactor", roughness}}}}}},
        {"buffers", {{{"uri", "sphere.bin"}, {"byteLength", bytes.size()}}}},
        {"bufferViews",
         {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", vertex_bytes}, {"byteStride", 24}},
          {{"buffer", 0}, {"byteOffset", vertex_bytes}, {"byteLength", indices.size() * 4}}}},
        {"accessors",
         {{{"bufferView", 0},
           {"componentType", 5126},
           {"count", vertex_count},
           {"type", "VEC3"},
           {"min", {-1, -1, -1}},
           {"max", {1, 1, 1}}},
          {{"bufferView", 0},
           {"byteOffset", 12},
           {"componentType", 5126},
           {"count", vertex_count},
           {"type", "VEC3"}},
          {{"bufferView", 1}, {"componentType", 5125}, {"count", indices.size()}, {"type", "SCALAR"}}}}};
    std::ofstream(dir / "sphere.gltf") << gltf.dump();
    return dir / "sphere.gltf";
}

// The directional albedo of glTF's BRDF (Appendix B) for a white base colour, the integral of
// f cos over the hemisphere at N.V = mu, by the midpoint rule in (theta, phi).
double directional_albedo(double mu, double metallic, double roughness) {
    const double alpha = std::max(roughness * roughness, 1e-3), a2 = alpha * alpha;
    const double f0 = 0.04 * (1.0 - metallic) + metallic;
    const double c_diff = 1.0 - metallic;
    const double v[3] = {std::sqrt(1.0 - mu * mu), 0.0, mu};
    constexpr int THETAS = 256, PHIS = 256;
    double sum = 0.0;
    for (int i = 0; i < THETAS; ++i) {
        const double theta = (i + 0.5) * (PI / 2) / THETAS;
        for (int j = 0; j < PHIS; ++j) {
            const double phi = (j + 0.5) * 2.0 * PI / PHIS;
            const double l[3] = {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                                 std::cos(theta)};
            double h[3] = {l[0] + v[0], l[1] + v[1], l[2] + v[2]};
            const double h_length = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
            for (double& c : h) {
                c /= h_length;
            }
            const double n_dot_l = l[2], n_dot_h = h[2];
            const double v_dot_h = std::abs(v[0] * h[0] + v[1] * h[1] + v[2] * h[2]);
            const double fresnel = f0 + (1.0 - f0) * std::pow(std::max(1.0 - v_dot_h, 0.0), 5.0);
            const double d = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
            const double distribution = a2 / (PI * d * d);
            const double visibility = 1.0 / ((n_dot_l + std::sqrt(a2 + (1.0 - a2) * n_dot_l * n_dot_l)) *
                                             (mu + std::sqrt(a2 + (1.0 - a2) * mu * mu)));
            const double f = (1.0 - fresnel) * c_diff / PI + fresnel * distribution * visibility;
            sum += f * n_dot_l * std::sin(theta);
        }
    }
    return sum * (PI / 2 / THETAS) * (2.0 * PI / PHIS);
}

class WhiteFurnace : public testing::TestWithParam<std::pair<double, double>> {
protected:
    std::atomic<uint32_t> validation_messages{0};
    lighting::ScratchDir scratch;
    void TearDown() override {
        EXPECT_EQ(validation_messages.load(), 0u) << "the validation layer reported messages (see stderr)";
    }
};

TEST_P(WhiteFurnace, EveryPixelShowsTheBrdfsAlbedo) {
    const auto [metallic, roughness] = GetParam();
    write_white_hdr(scratch.path() / "white.hdr");
    const image::HdrImage white = image::read_hdr(scratch.path() / "white.hdr");
    ASSERT_EQ(white.width, 32u);
    EXPECT_EQ(white.rgba[0], 1.0f);

    scene::SceneConfig config = lighting::base_config(); // no lights; the camera 2.2 from the origin
    config.shading = scene::Shading::Pbr;
    config.environment = scratch.path() / "white.hdr";
    config.background = glm::vec3(0.0f);
    test::Scene scene{scene::load_gltf(write_sphere(scratch.path(), metallic, roughness), {}), config, {}};
    test::OffscreenFrames frames(scene, scene::DebugView::None, {SIZE, SIZE}, validation_messages);
    frames.session().load_environment(white.width, white.height, white.rgba);
    const image::Rgba8Image image = frames.draw(config, scene::DebugView::None, 0.0);

    std::vector<double> albedo(65);
    for (size_t i = 0; i < albedo.size(); ++i) {
        albedo[i] = directional_albedo(std::max(double(i) / 64.0, 0.01), metallic, roughness);
    }
    const glm::dvec3 eye(config.camera.position);
    int checked = 0, worst = 0, darkest = 255, brightest = 0;
    for (uint32_t y = 0; y < SIZE; ++y) {
        for (uint32_t x = 0; x < SIZE; ++x) {
            const lighting::Ray ray = lighting::pixel_ray(config.camera, SIZE, SIZE, x + 0.5, y + 0.5);
            const double b = glm::dot(ray.origin, ray.direction);
            const double disc = b * b - (glm::dot(eye, eye) - RADIUS * RADIUS);
            if (disc <= 0.0) {
                continue;
            }
            const glm::dvec3 hit = ray.origin + ray.direction * (-b - std::sqrt(disc));
            const double mu = glm::dot(glm::normalize(hit), -ray.direction);
            if (mu < 0.2) {
                continue; // the silhouette: facets and edge pixels
            }
            const double at = mu * 64.0;
            const size_t i = std::min(size_t(at), albedo.size() - 2);
            const double want = albedo[i] + (albedo[i + 1] - albedo[i]) * (at - double(i));
            const int got = image.pixels[(size_t(y) * SIZE + x) * 4];
            worst = std::max(worst, std::abs(got - lighting::srgb8(want)));
            darkest = std::min(darkest, got);
            brightest = std::max(brightest, got);
            ++checked;
        }
    }
    EXPECT_GT(checked, int(SIZE * SIZE / 6));
    EXPECT_LE(worst, TOLERANCE) << "codes " << darkest << " to " << brightest;
    // The band: within the albedo's own range over the checked N.V, so no rim is darker than the
    // BRDF's energy loss there (the maps lose nothing of their own) and nothing is brighter.
    const auto [low, high] = std::minmax_element(albedo.begin() + 12, albedo.end());
    EXPECT_GE(darkest, lighting::srgb8(*low) - TOLERANCE);
    EXPECT_LE(brightest, lighting::srgb8(*high) + TOLERANCE);
    std::cout << "  furnace metallic " << metallic << " roughness " << roughness << ": codes " << darkest
              << " to " << brightest << ", albedo " << albedo[13] << " at N.V 0.2 to " << albedo[64]
              << " at 1\n";
}

INSTANTIATE_TEST_SUITE_P(Materials, WhiteFurnace,
                         testing::Values(std::pair(0.0, 1.0), std::pair(0.0, 0.5), std::pair(1.0, 0.6)));

} // namespace
