// Analytic pixel tests of the shading (docs/lighting.md): a hand-built glTF
// quad with constant textures, one light at a time, rendered headless under the validation layer,
// and every interior pixel compared with the value the definition gives for it.
#include <algorithm>
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "lighting_quad.h"
#include "scene/import/gltf/loader.h"

namespace {

using lighting::QuadSpec;

// 8-bit sRGB: lavapipe's float maths, sRGB decode of the textures and the rounding of the encode
// stay within 1-2 codes of the double-precision reference; 3 leaves margin without hiding a
// wrong term (each "deliberately wrong" check below misses by far more).
constexpr int TOLERANCE = 3;
constexpr uint32_t SIZE = 64;

scene::DirectionalConfig directional(glm::vec3 direction, float ambient, float diffuse, float specular) {
    scene::DirectionalConfig light;
    light.direction = direction;
    light.ambient = glm::vec3(ambient);
    light.diffuse = glm::vec3(diffuse);
    light.specular = glm::vec3(specular);
    return light;
}

scene::SceneConfig with_directional(const scene::DirectionalConfig& light) {
    scene::SceneConfig config = lighting::base_config();
    config.directional = light;
    return config;
}

// From above (+Y), the right (+X) and the front: every tilt of the normal map changes N.L.
const scene::DirectionalConfig ABOVE_RIGHT = directional({-1.0f, -1.0f, -1.5f}, 0.05f, 0.8f, 0.3f);

class Lighting : public testing::Test {
protected:
    // Outlives every session: the layer still reports while the device and instance are destroyed.
    std::atomic<uint32_t> validation_messages{0};
    lighting::ScratchDir scratch;

    void TearDown() override {
        EXPECT_EQ(validation_messages.load(), 0u) << "the validation layer reported messages (see stderr)";
    }

    // Writes the quad into its own folder and renders it under each config in one session.
    std::vector<image::Rgba8Image>
    render(const QuadSpec& spec, const std::vector<scene::SceneConfig>& configs, const std::string& label) {
        const std::filesystem::path dir = scratch.path() / label;
        std::filesystem::create_directories(dir);
        lighting::QuadSession session(lighting::write_quad(spec, dir), configs.front(), validation_messages,
                                      SIZE);
        std::vector<image::Rgba8Image> images;
        for (size_t i = 0; i < configs.size(); ++i) {
            images.push_back(session.render(configs[i], label + "_" + std::to_string(i)));
        }
        return images;
    }
    image::Rgba8Image render_one(const QuadSpec& spec, const scene::SceneConfig& config,
                                 const std::string& label) {
        return render(spec, {config}, label).front();
    }

    // Every checked pixel within TOLERANCE of the definition; returns the expectation.
    static lighting::ExpectedImage expect_match(const image::Rgba8Image& image, const QuadSpec& spec,
                                                const scene::SceneConfig& config, const std::string& what) {
        lighting::ExpectedImage expected = lighting::expect_quad(spec, config, SIZE, SIZE);
        const lighting::Comparison result = lighting::compare(image, expected, TOLERANCE);
        EXPECT_GT(result.checked, SIZE * SIZE / 2) << what << ": too few pixels checked";
        EXPECT_EQ(result.over, 0u) << what << ": " << result.describe();
        return expected;
    }

    // A deliberately wrong expectation must miss on at least `fraction` of the checked pixels:
    // proof that the tolerance can tell that mistake from the right answer.
    static void expect_mismatch(const image::Rgba8Image& image, const QuadSpec& spec,
                                const scene::SceneConfig& config, const std::string& mistake,
                                double fraction = 0.25, bool flip_back_normal = true) {
        const lighting::Comparison result = lighting::compare(
            image, lighting::expect_quad(spec, config, SIZE, SIZE, flip_back_normal), TOLERANCE);
        EXPECT_GT(double(result.over), fraction * double(result.checked))
            << "the tolerance does not catch " << mistake << ": " << result.describe();
    }
};

// Spread of the expected codes over the quad's checked pixels (largest channel range).
int expected_spread(const lighting::ExpectedImage& expected) {
    int lo = 255, hi = 0;
    for (const lighting::ExpectedPixel& pixel : expected.pixels) {
        if (pixel.checked && pixel.on_quad) {
            lo = std::min(lo, pixel.rgb[0]);
            hi = std::max(hi, pixel.rgb[0]);
        }
    }
    return hi - lo;
}

TEST_F(Lighting, DirectionalAloneAmbientDiffuseSpecular) {
    const QuadSpec spec;
    // Its mirror direction meets the eye at about (0.66, 0.88): a highlight on the quad.
    const scene::SceneConfig config = with_directional(directional({-0.3f, -0.4f, -1.0f}, 0.1f, 0.6f, 0.8f));
    const image::Rgba8Image image = render_one(spec, config, "directional");
    const lighting::ExpectedImage expected = expect_match(image, spec, config, "directional");
    EXPECT_GT(expected_spread(expected), 20) << "the highlight should make the quad vary";

    scene::SceneConfig no_specular = config;
    no_specular.directional->specular = glm::vec3(0.0f);
    expect_mismatch(image, spec, no_specular, "a missing specular term", 0.02);
    scene::SceneConfig no_ambient = config;
    no_ambient.directional->ambient = glm::vec3(0.0f);
    expect_mismatch(image, spec, no_ambient, "a missing ambient term", 0.5);
}

TEST_F(Lighting, PointAttenuationAtSeveralDistances) {
    struct Case {
        glm::vec3 position;
        scene::Attenuation attenuation;
    };
    // Close and steep, the original's mid range, and far with a weak constant term.
    const Case cases[] = {{{0.2f, 0.1f, 0.4f}, {1.0f, 0.7f, 1.8f}},
                          {{-0.5f, 0.4f, 1.2f}, {1.0f, 0.09f, 0.032f}},
                          {{0.6f, -0.6f, 3.0f}, {0.5f, 0.35f, 0.44f}}};
    std::vector<scene::SceneConfig> configs;
    for (const Case& c : cases) {
        scene::SceneConfig config = lighting::base_config();
        scene::PointConfig point;
        point.position = c.position;
        point.attenuation = c.attenuation;
        config.points = {point};
        configs.push_back(config);
    }
    const QuadSpec spec;
    const std::vector<image::Rgba8Image> images = render(spec, configs, "point");
    for (size_t i = 0; i < configs.size(); ++i) {
        const std::string what = "point light " + std::to_string(i);
        const lighting::ExpectedImage expected = expect_match(images[i], spec, configs[i], what);
        EXPECT_GT(expected_spread(expected), 10) << what << ": distance should vary over the quad";
        scene::SceneConfig linear_only = configs[i];
        linear_only.points[0].attenuation.quadratic = 0.0f;
        expect_mismatch(images[i], spec, linear_only, what + " without its quadratic term");
    }
}

TEST_F(Lighting, SpotInnerConeSoftEdgeAndOutside) {
    // The flashlight at the camera, and a fixed spot aimed a little off the quad's centre.
    scene::SpotConfig flashlight;
    flashlight.ambient = glm::vec3(0.05f);
    flashlight.attenuation = {1.0f, 0.05f, 0.02f};
    flashlight.cutoff_deg = 10.0f;
    flashlight.outer_cutoff_deg = 16.0f;
    scene::SpotConfig fixed = flashlight;
    fixed.follow_camera = false;
    fixed.position = {0.3f, 0.2f, 1.2f};
    fixed.direction = {-0.1f, 0.0f, -1.0f};
    fixed.cutoff_deg = 15.0f;
    fixed.outer_cutoff_deg = 25.0f;
    std::vector<scene::SceneConfig> configs;
    for (const scene::SpotConfig& spot : {flashlight, fixed}) {
        scene::SceneConfig config = lighting::base_config();
        config.spot = spot;
        configs.push_back(config);
    }
    const QuadSpec spec;
    const std::vector<image::Rgba8Image> images = render(spec, configs, "spot");
    for (size_t i = 0; i < configs.size(); ++i) {
        const std::string what = "spot " + std::to_string(i);
        const lighting::ExpectedImage expected = expect_match(images[i], spec, configs[i], what);
        int inner = 0, edge = 0, outside = 0;
        const lighting::SpotPose pose = lighting::spot_pose(configs[i]);
        for (const lighting::ExpectedPixel& pixel : expected.pixels) {
            if (pixel.checked && pixel.on_quad) {
                const double cone = lighting::spot_cone(*configs[i].spot, pose, pixel.hit);
                (cone >= 1.0 ? inner : cone <= 0.0 ? outside : edge) += 1;
            }
        }
        EXPECT_GT(inner, 20) << what;
        EXPECT_GT(edge, 20) << what;
        EXPECT_GT(outside, 20) << what;
        scene::SceneConfig hard_edge = configs[i];
        hard_edge.spot->outer_cutoff_deg = hard_edge.spot->cutoff_deg;
        expect_mismatch(images[i], spec, hard_edge, what + " with a hard edge", 0.02);
    }
}

TEST_F(Lighting, PhongAndBlinnSpecular) {
    const QuadSpec spec;
    scene::SceneConfig phong = with_directional(directional({-0.3f, -0.4f, -1.0f}, 0.05f, 0.3f, 1.0f));
    scene::SceneConfig blinn = phong;
    blinn.shading = scene::Shading::Blinn;
    const std::vector<image::Rgba8Image> images = render(spec, {phong, blinn}, "shading");
    expect_match(images[0], spec, phong, "phong");
    expect_match(images[1], spec, blinn, "blinn");
    expect_mismatch(images[0], spec, blinn, "Blinn's half vector where Phong's reflection belongs", 0.1);
    expect_mismatch(images[1], spec, phong, "Phong's reflection where Blinn's half vector belongs", 0.1);
}

TEST_F(Lighting, ShininessExponents) {
    const QuadSpec spec;
    scene::SceneConfig broad = with_directional(directional({-0.3f, -0.4f, -1.0f}, 0.05f, 0.3f, 1.0f));
    broad.shininess = 8.0f;
    scene::SceneConfig tight = broad;
    tight.shininess = 96.0f;
    const image::Rgba8Image broad_image = render_one(spec, broad, "shininess8");
    const image::Rgba8Image tight_image = render_one(spec, tight, "shininess96");
    expect_match(broad_image, spec, broad, "shininess 8");
    expect_match(tight_image, spec, tight, "shininess 96");
    expect_mismatch(broad_image, spec, tight, "exponent 96 for 8");
}

TEST_F(Lighting, NormalMapsTiltedAlongXAndY) {
    struct Case {
        const char* name;
        lighting::Rgb8 normal;
        float scale;
        std::function<void(QuadSpec&)> mistake; // a plausible bug the tolerance must catch
        const char* mistake_name;
    };
    auto flip = [](size_t channel) {
        return [channel](QuadSpec& s) { (*s.normal)[channel] = uint8_t(255 - (*s.normal)[channel]); };
    };
    const Case cases[] = {
        {"x", {210, 128, 220}, 1.0f, flip(0), "the red channel (tangent) flipped"},
        {"y", {128, 210, 220}, 1.0f, flip(1), "the green channel flipped (image-up read as down)"},
        {"y_scaled", {128, 250, 200}, 0.4f, [](QuadSpec& s) { s.normal_scale = 1.0f; }, "scale ignored"},
    };
    const scene::SceneConfig config = with_directional(ABOVE_RIGHT);
    QuadSpec flat;
    flat.normal = lighting::Rgb8{128, 128, 255};
    const image::Rgba8Image flat_image = render_one(flat, config, "flat");
    const lighting::ExpectedImage flat_expected = expect_match(flat_image, flat, config, "flat");
    const double flat_mean = lighting::mean_on_quad(flat_image, flat_expected);

    for (const Case& c : cases) {
        QuadSpec spec;
        spec.normal = c.normal;
        spec.normal_scale = c.scale;
        const image::Rgba8Image image = render_one(spec, config, c.name);
        const lighting::ExpectedImage expected = expect_match(image, spec, config, c.name);
        // Tilted toward the light (image-up is +Y, where the light comes from): brighter than flat.
        EXPECT_GT(lighting::mean_on_quad(image, expected), flat_mean + 5.0) << c.name;
        QuadSpec wrong = spec;
        c.mistake(wrong);
        expect_mismatch(image, wrong, config, std::string(c.name) + ": " + c.mistake_name, 0.5);
    }
}

TEST_F(Lighting, MirroredUvsWithGeneratedTangents) {
    const scene::SceneConfig config = with_directional(ABOVE_RIGHT);
    auto quad = [](bool mirror, lighting::Rgb8 normal) {
        QuadSpec spec;
        spec.mirror_u = mirror;
        spec.write_tangents = false;
        spec.normal = normal;
        return spec;
    };
    // Tilted along V only, the mirrored quad must light exactly as the plain one.
    const QuadSpec plain = quad(false, {128, 205, 225});
    const QuadSpec mirrored = quad(true, {128, 205, 225});
    const image::Rgba8Image plain_image = render_one(plain, config, "plain");
    const image::Rgba8Image mirrored_image = render_one(mirrored, config, "mirrored");
    expect_match(plain_image, plain, config, "plain");
    const lighting::ExpectedImage expected = expect_match(mirrored_image, mirrored, config, "mirrored");
    lighting::ExpectedImage plain_as_expected = expected;
    for (size_t i = 0; i < plain_as_expected.pixels.size(); ++i) {
        for (size_t c = 0; c < 3; ++c) {
            plain_as_expected.pixels[i].rgb[c] = plain_image.pixels[i * 4 + c];
        }
    }
    const lighting::Comparison same = lighting::compare(mirrored_image, plain_as_expected, 1);
    EXPECT_EQ(same.over, 0u) << "mirrored vs plain: " << same.describe();

    // Tilted along U, the tangent must point along increasing u, toward world -X here.
    const QuadSpec mirrored_x = quad(true, {205, 128, 225});
    const image::Rgba8Image mirrored_x_image = render_one(mirrored_x, config, "mirrored_x");
    expect_match(mirrored_x_image, mirrored_x, config, "mirrored, tilted along u");
    QuadSpec unmirrored_x = mirrored_x;
    unmirrored_x.mirror_u = false;
    expect_mismatch(mirrored_x_image, unmirrored_x, config, "a tangent along +X on the mirrored quad", 0.5);

    for (const QuadSpec& spec : {plain, mirrored}) {
        const std::filesystem::path dir = scratch.path() / (spec.mirror_u ? "check_mirrored" : "check_plain");
        std::filesystem::create_directories(dir);
        const scene::Model model = scene::load_gltf(lighting::write_quad(spec, dir), {});
        ASSERT_EQ(model.primitives.size(), 1u);
        EXPECT_TRUE(model.primitives[0].tangents_generated) << "the file has no TANGENT";
    }
}

TEST_F(Lighting, DoubleSidedQuadSeenFromTheBack) {
    QuadSpec spec;
    spec.double_sided = true;
    // Seen from -Z and lit from behind: only the flipped normal faces the light.
    scene::SceneConfig config = with_directional(directional({0.3f, -0.5f, 1.0f}, 0.05f, 0.7f, 0.6f));
    config.camera.position = {0.0f, 0.0f, -2.2f};
    const image::Rgba8Image image = render_one(spec, config, "back");
    expect_match(image, spec, config, "back face");
    expect_mismatch(image, spec, config, "the front's normal on the back face", 0.5, false);

    // Single-sided, the same view is culled: background only (expect_quad knows).
    QuadSpec single = spec;
    single.double_sided = false;
    expect_match(render_one(single, config, "back_culled"), single, config, "culled back face");
}

TEST_F(Lighting, AlphaMaskShowsTheBackgroundBelowTheCutoff) {
    QuadSpec spec;
    spec.alpha_mode = "MASK";
    spec.alpha_cutoff = 0.5f;
    spec.checker_alpha = 64; // 0.25: two quadrants cut away
    const scene::SceneConfig config = with_directional(ABOVE_RIGHT);
    const image::Rgba8Image image = render_one(spec, config, "mask");
    const lighting::ExpectedImage expected = expect_match(image, spec, config, "mask");
    const std::array<int, 3> background = {lighting::srgb8(config.background.r),
                                           lighting::srgb8(config.background.g),
                                           lighting::srgb8(config.background.b)};
    int cut = 0, kept = 0;
    for (const lighting::ExpectedPixel& pixel : expected.pixels) {
        if (pixel.checked && pixel.on_quad) {
            (pixel.rgb == background ? cut : kept) += 1;
        }
    }
    EXPECT_GT(cut, 200);
    EXPECT_GT(kept, 200);
    QuadSpec opaque = spec;
    opaque.alpha_mode = "OPAQUE";
    expect_mismatch(image, opaque, config, "the cutoff ignored", 0.2);
}

TEST_F(Lighting, AlphaBlendOverTheBackground) {
    QuadSpec spec;
    spec.alpha_mode = "BLEND";
    spec.diffuse[3] = 128;
    const scene::SceneConfig config = with_directional(ABOVE_RIGHT);
    const image::Rgba8Image image = render_one(spec, config, "blend");
    expect_match(image, spec, config, "blend");
    QuadSpec opaque = spec;
    opaque.alpha_mode = "OPAQUE";
    expect_mismatch(image, opaque, config, "no blending", 0.5);
}

// PBR shading (docs/lighting.md, "Physically based shading") against glTF 2.0's BRDF evaluated
// per pixel on the CPU.

QuadSpec metallic_roughness_quad(float metallic, float roughness) {
    QuadSpec spec;
    spec.metallic_roughness = lighting::MetallicRoughnessSpec{};
    spec.metallic_roughness->metallic = metallic;
    spec.metallic_roughness->roughness = roughness;
    return spec;
}

scene::SceneConfig pbr(scene::SceneConfig config) {
    config.shading = scene::Shading::Pbr;
    return config;
}

// Its half vector meets the normal near (0.66, 0.88) of the quad: a highlight on it.
const scene::DirectionalConfig HIGHLIGHT = directional({-0.3f, -0.4f, -1.0f}, 0.05f, 0.8f, 0.5f);

TEST_F(Lighting, PbrDielectricRoughAndGlossy) {
    const scene::SceneConfig config = pbr(with_directional(HIGHLIGHT));
    for (const float roughness : {0.8f, 0.3f}) {
        const QuadSpec spec = metallic_roughness_quad(0.0f, roughness);
        const std::string name = "dielectric_r" + std::to_string(int(roughness * 10));
        const image::Rgba8Image image = render_one(spec, config, name);
        const lighting::ExpectedImage expected = expect_match(image, spec, config, name);
        if (roughness < 0.5f) {
            EXPECT_GT(expected_spread(expected), 20) << name << ": the highlight should make the quad vary";
        }
        expect_mismatch(image, spec, with_directional(HIGHLIGHT), name + " shaded as Phong", 0.25);
        const QuadSpec other = metallic_roughness_quad(0.0f, roughness < 0.5f ? 0.5f : 0.4f);
        expect_mismatch(image, other, config, name + " with another roughness", 0.02);
    }
}

TEST_F(Lighting, PbrMetalFromTheTextureUnderAnAttenuatedPointLight) {
    scene::SceneConfig config = pbr(lighting::base_config());
    scene::PointConfig point;
    point.position = {-0.4f, 0.5f, 1.1f};
    point.attenuation = {1.0f, 0.35f, 0.44f};
    point.ambient = glm::vec3(0.03f);
    point.diffuse = {1.0f, 0.9f, 0.8f};
    config.points = {point};
    // Metallic from the texture's blue (1 * 230 / 255), roughness from its green (0.9 * 120 / 255).
    QuadSpec spec = metallic_roughness_quad(1.0f, 0.9f);
    spec.diffuse = {230, 180, 90, 255};
    spec.metallic_roughness->texture = lighting::Rgb8{0, 120, 230};
    const image::Rgba8Image image = render_one(spec, config, "metal");
    const lighting::ExpectedImage expected = expect_match(image, spec, config, "metal");
    EXPECT_GT(expected_spread(expected), 10) << "distance and the highlight should vary over the quad";
    QuadSpec swapped = spec; // roughness read from blue and metallic from green
    swapped.metallic_roughness->texture = lighting::Rgb8{0, 230, 120};
    expect_mismatch(image, swapped, config, "roughness and metallic channels swapped", 0.25);
    scene::SceneConfig linear_only = config;
    linear_only.points[0].attenuation.quadratic = 0.0f;
    expect_mismatch(image, spec, linear_only, "the point light without its quadratic term", 0.25);
}

TEST_F(Lighting, PbrFactorsOcclusionAndEmission) {
    // A strong ambient term shows the occlusion; the emission adds on top, scaled by its strength.
    const scene::SceneConfig config =
        pbr(with_directional(directional({0.2f, -0.3f, -1.0f}, 0.3f, 0.5f, 0.5f)));
    QuadSpec spec = metallic_roughness_quad(0.4f, 0.6f);
    spec.diffuse_factor = {0.9f, 0.7f, 0.5f, 1.0f};
    spec.metallic_roughness->occlusion = 64;
    spec.metallic_roughness->occlusion_strength = 0.8f;
    spec.metallic_roughness->emissive = {0.05f, 0.02f, 0.0f};
    spec.metallic_roughness->emissive_strength = 2.0f;
    const image::Rgba8Image image = render_one(spec, config, "occlusion");
    expect_match(image, spec, config, "factors, occlusion and emission");
    QuadSpec no_occlusion = spec;
    no_occlusion.metallic_roughness->occlusion.reset();
    expect_mismatch(image, no_occlusion, config, "the occlusion map ignored", 0.5);
    QuadSpec weak_emission = spec;
    weak_emission.metallic_roughness->emissive_strength = 1.0f;
    expect_mismatch(image, weak_emission, config, "emissiveStrength ignored", 0.5);

    // Phong shading of the same material: occlusion is a PBR input only.
    const scene::SceneConfig phong = with_directional(*config.directional);
    expect_match(render_one(spec, phong, "occlusion_phong"), spec, phong, "the same material under Phong");
}

TEST_F(Lighting, PbrIorAndSpecularExtensionChangeF0) {
    const scene::SceneConfig config = pbr(with_directional(HIGHLIGHT));
    QuadSpec spec = metallic_roughness_quad(0.2f, 0.35f);
    spec.diffuse = {90, 110, 160, 255};
    spec.metallic_roughness->texture = lighting::Rgb8{0, 255, 255}; // read from its own slot
    spec.metallic_roughness->ior = 2.4f;
    spec.metallic_roughness->specular = 0.7f;
    spec.metallic_roughness->specular_color = {1.5f, 1.0f, 0.4f};
    const image::Rgba8Image image = render_one(spec, config, "specular_extension");
    expect_match(image, spec, config, "KHR_materials_ior and KHR_materials_specular");
    QuadSpec plain_f0 = spec;
    plain_f0.metallic_roughness->ior.reset();
    plain_f0.metallic_roughness->specular.reset();
    expect_mismatch(image, plain_f0, config, "F0 = 0.04 despite the extensions", 0.02);
}

TEST_F(Lighting, PbrSpecularColourAndStrengthMaps) {
    const scene::SceneConfig config = pbr(with_directional(HIGHLIGHT));
    QuadSpec spec = metallic_roughness_quad(0.0f, 0.35f);
    spec.specular = {255, 140, 60, 160}; // the colour map's rgb (sRGB) and the strength map's a
    spec.metallic_roughness->specular = 1.0f;
    spec.metallic_roughness->specular_color = {2.0f, 2.0f, 2.0f};
    spec.metallic_roughness->specular_textures = true;
    const image::Rgba8Image image = render_one(spec, config, "specular_maps");
    expect_match(image, spec, config, "specularColorTexture and specularTexture");
    QuadSpec no_maps = spec;
    no_maps.metallic_roughness->specular_textures = false;
    expect_mismatch(image, no_maps, config, "the specular maps ignored", 0.02);
    const scene::SceneConfig phong = with_directional(HIGHLIGHT);
    expect_match(render_one(spec, phong, "specular_maps_phong"), spec, phong,
                 "the same material under Phong");
}

TEST_F(Lighting, PbrSpotThroughAPackedNormalMap) {
    scene::SpotConfig spot;
    spot.follow_camera = false;
    spot.position = {0.3f, 0.2f, 1.2f};
    spot.direction = {-0.1f, 0.0f, -1.0f};
    spot.cutoff_deg = 15.0f;
    spot.outer_cutoff_deg = 25.0f;
    spot.attenuation = {1.0f, 0.05f, 0.02f};
    scene::SceneConfig config = pbr(lighting::base_config());
    config.spot = spot;
    // The normal map and the metallic-roughness map share size, uv set and sampler: packed in one
    // image, whose normal's z is rebuilt from x and y, so the texel is (nearly) a unit vector.
    QuadSpec spec = metallic_roughness_quad(0.0f, 1.0f);
    spec.normal = lighting::Rgb8{150, 180, 241};
    spec.metallic_roughness->texture = lighting::Rgb8{0, 110, 0};
    const image::Rgba8Image image = render_one(spec, config, "spot");
    expect_match(image, spec, config, "spot, packed normal map");
    QuadSpec green_down = spec;
    (*green_down.normal)[1] = uint8_t(255 - (*green_down.normal)[1]);
    expect_mismatch(image, green_down, config, "the normal map's green channel flipped", 0.1);
    scene::SceneConfig hard_edge = config;
    hard_edge.spot->outer_cutoff_deg = hard_edge.spot->cutoff_deg;
    expect_mismatch(image, spec, hard_edge, "a hard-edged cone", 0.02);
}

TEST_F(Lighting, PbrWhiteLambertianFacingALightShowsItsColour) {
    // Roughness 1 and no specular reflection (specularFactor 0): only the Lambertian term, which at
    // the quad's centre faces the light head-on.
    scene::SceneConfig config = pbr(with_directional(directional({0.0f, 0.0f, -1.0f}, 0.0f, 0.6f, 1.0f)));
    QuadSpec spec = metallic_roughness_quad(0.0f, 1.0f);
    spec.diffuse = {255, 255, 255, 255};
    spec.metallic_roughness->specular = 0.0f;
    const image::Rgba8Image image = render_one(spec, config, "lambert");
    const lighting::ExpectedImage expected = expect_match(image, spec, config, "white Lambertian");
    const size_t centre = (SIZE / 2) * SIZE + SIZE / 2;
    for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(expected.pixels[centre].rgb[size_t(c)], lighting::srgb8(0.6));
        EXPECT_NEAR(image.pixels[centre * 4 + size_t(c)], lighting::srgb8(0.6), 1);
    }
}

} // namespace
