// A textured quad written as a glTF file, rendered through render::OffscreenSession, and the image
// the shading definition predicts for it, pixel by pixel (lighting_reference.h).
#pragma once
#include <array>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "image/image_file.h"
#include "lighting_reference.h"
#include "offscreen_frames.h"
#include "scene/config/scene_config.h"

namespace lighting {

using Rgba8 = std::array<uint8_t, 4>;
using Rgb8 = std::array<uint8_t, 3>;

// A core metallic-roughness material for the quad, in place of the specular-glossiness one: its
// base colour is QuadSpec's diffuse texel (baseColorTexture) times diffuse_factor; QuadSpec's
// specular and specular_factor are not used.
struct MetallicRoughnessSpec {
    float metallic = 0.0f;            // metallicFactor
    float roughness = 0.5f;           // roughnessFactor
    std::optional<Rgb8> texture;      // metallicRoughnessTexture's constant texel: g roughness, b metallic
    std::optional<uint8_t> occlusion; // occlusionTexture's constant red
    float occlusion_strength = 1.0f;
    glm::vec3 emissive{0.0f};       // emissiveFactor
    float emissive_strength = 1.0f; // KHR_materials_emissive_strength, written when not 1
    std::optional<float> ior;       // KHR_materials_ior
    std::optional<float> specular;  // KHR_materials_specular's specularFactor, with specular_color
    glm::vec3 specular_color{1.0f}; // its specularColorFactor
    // Its specularColorTexture and specularTexture: QuadSpec's specular texel (rgb sRGB colour, a strength).
    bool specular_textures = false;
};

// The quad spans [-1, 1]^2 of the world XY plane (z = 0) and faces +Z, with a
// KHR_materials_pbrSpecularGlossiness material (or metallic_roughness's) whose textures are
// constant 2x2 PNGs. Its UVs follow
// glTF: u grows toward +X (toward -X when mirror_u), v grows toward -Y (image-up is world +Y).
struct QuadSpec {
    Rgba8 diffuse{200, 150, 100, 255};  // diffuseTexture: rgb sRGB, alpha linear
    glm::vec4 diffuse_factor{1.0f};     // diffuseFactor
    Rgba8 specular{180, 180, 180, 255}; // specularGlossinessTexture: rgb sRGB (a = glossiness, unused)
    glm::vec3 specular_factor{1.0f};    // specularFactor
    std::optional<Rgb8> normal;         // normalTexture's constant texel; none: no normal map
    float normal_scale = 1.0f;          // normalTexture.scale
    bool mirror_u = false;
    bool write_tangents = true; // false: no TANGENT, the loader generates them
    bool double_sided = false;
    std::string alpha_mode = "OPAQUE";
    float alpha_cutoff = 0.5f; // written for MASK only
    // When set, the diffuse texels of the top-right and bottom-left quadrants of the UV square get
    // this alpha, sampled NEAREST so that each quadrant is one texel: a per-pixel alpha pattern.
    std::optional<uint8_t> checker_alpha;
    std::optional<MetallicRoughnessSpec> metallic_roughness;
};

// Writes quad.gltf, quad.bin and the PNG textures into `dir`; returns the .gltf path.
std::filesystem::path write_quad(const QuadSpec& spec, const std::filesystem::path& dir);

// The scene every test starts from: no lights, camera on +Z looking at the quad's centre head-on,
// the quad filling most of the frame, shininess fixed by the scene file, no light cubes.
scene::SceneConfig base_config();

// The tangent-space normal the shaders should use for a texel, before any back-face flip.
glm::dvec3 tangent_space_normal(const QuadSpec& spec);

struct ExpectedPixel {
    bool checked = false; // false: within 2 pixels of an edge of the quad or of a texel
    bool on_quad = false; // the pixel-centre ray hits the quad (whether or not it is drawn)
    glm::dvec3 hit{0.0};  // where it hits the quad's plane
    std::array<int, 3> rgb{0, 0, 0};
};

struct ExpectedImage {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<ExpectedPixel> pixels; // rows top to bottom
    const ExpectedPixel& at(uint32_t x, uint32_t y) const { return pixels[size_t(y) * width + x]; }
};

// The image the shading definition predicts for the quad under `config`: each pixel centre's ray
// is intersected with the quad, shaded, masked or blended over the background, and encoded.
// flip_back_normal = false predicts the mistake of lighting a back face with the front's normal.
ExpectedImage expect_quad(const QuadSpec& spec, const scene::SceneConfig& config, uint32_t width,
                          uint32_t height, bool flip_back_normal = true);

struct Comparison {
    size_t checked = 0;
    size_t over = 0; // pixels with a channel off by more than the tolerance
    int worst = 0;   // largest channel difference
    uint32_t worst_x = 0, worst_y = 0;
    std::array<int, 3> got{}, want{};
    std::string describe() const;
};

// Compares RGB (not alpha) on the checked pixels.
Comparison compare(const image::Rgba8Image& image, const ExpectedImage& expected, int tolerance);

// Mean of the RGB codes over the checked on-quad pixels.
double mean_on_quad(const image::Rgba8Image& image, const ExpectedImage& expected);

// A per-test scratch folder under the system temp dir, removed at the end.
class ScratchDir {
public:
    ScratchDir();
    ~ScratchDir();
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

// One device, renderer and uploaded quad; render() may change camera, lights and shading between
// frames, but not the shininess override, which is baked into the uploaded materials.
class QuadSession {
public:
    QuadSession(const std::filesystem::path& gltf, const scene::SceneConfig& config,
                std::atomic<uint32_t>& validation_messages, uint32_t size = 64,
                VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);

    // Renders a frame; with VKPHONG_TEST_KEEP set also writes it to
    // $TMPDIR/vkphong_lighting/<test>_<label>.png for a person to look at.
    image::Rgba8Image render(const scene::SceneConfig& config, const std::string& label);

private:
    test::Scene scene_; // the frames keep a reference to its model: declared first, destroyed last
    test::OffscreenFrames frames_;
};

} // namespace lighting
