#include "lighting_quad.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "scene/import/gltf/loader.h"

namespace lighting {
namespace {

using nlohmann::json;

constexpr int GL_FLOAT = 5126;
constexpr int GL_UNSIGNED_SHORT = 5123;
constexpr int GL_NEAREST = 9728;
constexpr int BORDER_PIXELS = 2; // rasterisation and texel filtering blur this much around an edge

// The quad's corners, counter-clockwise seen from +Z (glTF front faces).
constexpr std::array<glm::vec2, 4> CORNERS{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}};

// glTF UVs of a point of the quad: v grows downward in the image, which is world -Y here.
glm::dvec2 quad_uv(const QuadSpec& spec, glm::dvec2 xy) {
    const double u = (xy.x + 1.0) / 2.0;
    return {spec.mirror_u ? 1.0 - u : u, (1.0 - xy.y) / 2.0};
}

// The world-space tangent frame glTF defines for the quad: T along increasing u, B toward
// image-up (decreasing v), N the face normal.
glm::dmat3 quad_tbn(const QuadSpec& spec) {
    return {glm::dvec3(spec.mirror_u ? -1.0 : 1.0, 0.0, 0.0), glm::dvec3(0.0, 1.0, 0.0),
            glm::dvec3(0.0, 0.0, 1.0)};
}

// Which texel quadrant (0..3) of the 2x2 textures a UV falls in, when that matters.
int quadrant(const QuadSpec& spec, glm::dvec2 uv) {
    if (!spec.checker_alpha) {
        return 0;
    }
    const int column = std::clamp(int(std::floor(uv.x * 2.0)), 0, 1);
    const int row = std::clamp(int(std::floor(uv.y * 2.0)), 0, 1);
    return row * 2 + column;
}

// Quadrants 1 (top-right) and 2 (bottom-left) carry the checker alpha.
Rgba8 diffuse_texel(const QuadSpec& spec, int quadrant_index) {
    Rgba8 texel = spec.diffuse;
    if (spec.checker_alpha && (quadrant_index == 1 || quadrant_index == 2)) {
        texel[3] = *spec.checker_alpha;
    }
    return texel;
}

void write_texture(const std::filesystem::path& file, const QuadSpec& spec, const Rgba8& constant,
                   bool checker) {
    image::Rgba8Image texture{2, 2, std::vector<uint8_t>(16)};
    for (size_t i = 0; i < texture.pixels.size(); ++i) {
        const Rgba8 texel = checker ? diffuse_texel(spec, int(i / 4)) : constant;
        texture.pixels[i] = texel[i % 4];
    }
    image::write_png(file, texture);
}

// Appends floats to the buffer and describes them by a buffer view and an accessor.
struct BufferWriter {
    std::vector<uint8_t> bytes;
    json views = json::array();
    json accessors = json::array();

    template <class T>
    int add(const std::vector<T>& values, int component_type, const char* type, size_t count,
            json extra = json::object()) {
        while (bytes.size() % 4 != 0) {
            bytes.push_back(0);
        }
        const size_t offset = bytes.size();
        bytes.resize(offset + values.size() * sizeof(T));
        std::memcpy(bytes.data() + offset, values.data(), values.size() * sizeof(T));
        views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", values.size() * sizeof(T)}});
        json accessor = {{"bufferView", int(views.size()) - 1},
                         {"componentType", component_type},
                         {"count", count},
                         {"type", type}};
        accessor.update(extra);
        accessors.push_back(accessor);
        return int(accessors.size()) - 1;
    }
};

json texture_info(int index) {
    return {{"index", index}};
}

json vec_json(const glm::vec3& v) {
    return {v.x, v.y, v.z};
}
json vec_json(const glm::vec4& v) {
    return {v.x, v.y, v.z, v.w};
}

// Replaces the specular-glossiness extension of `material` with spec.metallic_roughness's core
// material and extensions, appending its textures' images.
void write_metallic_roughness(const QuadSpec& spec, const std::filesystem::path& dir, json& material,
                              json& images, json& extensions_used) {
    const MetallicRoughnessSpec& mr = *spec.metallic_roughness;
    json pbr = {{"baseColorTexture", texture_info(0)},
                {"baseColorFactor", vec_json(spec.diffuse_factor)},
                {"metallicFactor", mr.metallic},
                {"roughnessFactor", mr.roughness}};
    auto add_image = [&](const char* name, const Rgba8& texel) {
        write_texture(dir / name, spec, texel, false);
        images.push_back({{"uri", name}});
        return int(images.size()) - 1;
    };
    if (mr.texture) {
        const Rgb8& t = *mr.texture;
        pbr["metallicRoughnessTexture"] =
            texture_info(add_image("metallic_roughness.png", {t[0], t[1], t[2], 255}));
    }
    material["pbrMetallicRoughness"] = pbr;
    if (mr.occlusion) {
        material["occlusionTexture"] = {{"index", add_image("occlusion.png", {*mr.occlusion, 0, 0, 255})},
                                        {"strength", mr.occlusion_strength}};
    }
    material["emissiveFactor"] = vec_json(mr.emissive);
    json extensions = json::object();
    if (mr.emissive_strength != 1.0f) {
        extensions["KHR_materials_emissive_strength"] = {{"emissiveStrength", mr.emissive_strength}};
    }
    if (mr.ior) {
        extensions["KHR_materials_ior"] = {{"ior", *mr.ior}};
    }
    if (mr.specular) {
        extensions["KHR_materials_specular"] = {{"specularFactor", *mr.specular},
                                                {"specularColorFactor", vec_json(mr.specular_color)}};
        if (mr.specular_textures) {
            extensions["KHR_materials_specular"]["specularColorTexture"] = texture_info(1);
            extensions["KHR_materials_specular"]["specularTexture"] = texture_info(1);
        }
    }
    extensions_used = json::array();
    for (const auto& [name, value] : extensions.items()) {
        extensions_used.push_back(name);
    }
    material["extensions"] = extensions;
}

// The PBR inputs of spec.metallic_roughness (linear), with the Phong inputs the loader derives
// from the same material (docs/lighting.md, "From glTF materials to Phong inputs").
void metallic_roughness_inputs(const QuadSpec& spec, SurfaceSample& surface) {
    const MetallicRoughnessSpec& mr = *spec.metallic_roughness;
    surface.base_color = surface.kd;
    surface.metallic = mr.metallic * (mr.texture ? (*mr.texture)[2] / 255.0 : 1.0);
    surface.roughness = mr.roughness * (mr.texture ? (*mr.texture)[1] / 255.0 : 1.0);
    surface.occlusion = mr.occlusion ? 1.0 + mr.occlusion_strength * (*mr.occlusion / 255.0 - 1.0) : 1.0;
    const double ior = mr.ior.value_or(1.5f);
    const double reflectance = (ior - 1.0) / (ior + 1.0);
    glm::dvec3 color_map(1.0);
    double strength_map = 1.0;
    if (mr.specular_textures) {
        color_map = glm::dvec3(srgb8_to_linear(spec.specular[0]), srgb8_to_linear(spec.specular[1]),
                               srgb8_to_linear(spec.specular[2]));
        strength_map = spec.specular[3] / 255.0;
    }
    const double weight = mr.specular.value_or(1.0f) * strength_map;
    surface.dielectric_f0 =
        glm::min(reflectance * reflectance * glm::dvec3(mr.specular_color) * color_map, glm::dvec3(1.0)) *
        weight;
    surface.specular_weight = weight;
    // Phong: KHR_materials_specular's colour, else the metallic-roughness mapping.
    // Phong's Ks for KHR_materials_specular is the colour map times both factors (no strength map).
    surface.ks = mr.specular ? glm::dvec3(mr.specular_color) * color_map * double(*mr.specular)
                             : glm::mix(glm::dvec3(0.04), surface.kd, surface.metallic);
}

glm::dvec3 emission(const QuadSpec& spec) {
    return spec.metallic_roughness ? glm::dvec3(spec.metallic_roughness->emissive) *
                                         double(spec.metallic_roughness->emissive_strength)
                                   : glm::dvec3(0.0);
}

std::string current_test_name() {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    return info ? std::string(info->test_suite_name()) + "." + info->name() : "lighting";
}

} // namespace

std::filesystem::path write_quad(const QuadSpec& spec, const std::filesystem::path& dir) {
    std::vector<float> positions, normals, uvs, tangents;
    const glm::dmat3 tbn = quad_tbn(spec);
    // glTF: bitangent = cross(N, T) * w.
    const float handedness = glm::dot(glm::cross(tbn[2], tbn[0]), tbn[1]) > 0.0 ? 1.0f : -1.0f;
    for (const glm::vec2& corner : CORNERS) {
        const glm::dvec2 uv = quad_uv(spec, corner);
        positions.insert(positions.end(), {corner.x, corner.y, 0.0f});
        normals.insert(normals.end(), {0.0f, 0.0f, 1.0f});
        uvs.insert(uvs.end(), {float(uv.x), float(uv.y)});
        tangents.insert(tangents.end(), {float(tbn[0].x), float(tbn[0].y), float(tbn[0].z), handedness});
    }
    BufferWriter buffer;
    json attributes = {
        {"POSITION", buffer.add(positions, GL_FLOAT, "VEC3", 4, {{"min", {-1, -1, 0}}, {"max", {1, 1, 0}}})},
        {"NORMAL", buffer.add(normals, GL_FLOAT, "VEC3", 4)},
        {"TEXCOORD_0", buffer.add(uvs, GL_FLOAT, "VEC2", 4)}};
    if (spec.write_tangents) {
        attributes["TANGENT"] = buffer.add(tangents, GL_FLOAT, "VEC4", 4);
    }
    const int indices = buffer.add(std::vector<uint16_t>{0, 1, 2, 0, 2, 3}, GL_UNSIGNED_SHORT, "SCALAR", 6);
    std::ofstream(dir / "quad.bin", std::ios::binary)
        .write(reinterpret_cast<const char*>(buffer.bytes.data()), std::streamsize(buffer.bytes.size()));

    write_texture(dir / "diffuse.png", spec, spec.diffuse, spec.checker_alpha.has_value());
    write_texture(dir / "specular.png", spec, spec.specular, false);
    json images = json::array({{{"uri", "diffuse.png"}}, {{"uri", "specular.png"}}});
    json material = {{"name", "quad"},
                     {"doubleSided", spec.double_sided},
                     {"alphaMode", spec.alpha_mode},
                     {"extensions",
                      {{"KHR_materials_pbrSpecularGlossiness",
                        {{"diffuseTexture", texture_info(0)},
                         {"diffuseFactor", vec_json(spec.diffuse_factor)},
                         {"specularGlossinessTexture", texture_info(1)},
                         {"specularFactor", vec_json(spec.specular_factor)},
                         {"glossinessFactor", 1.0}}}}}};
    if (spec.alpha_mode == "MASK") {
        material["alphaCutoff"] = spec.alpha_cutoff;
    }
    if (spec.normal) {
        const Rgb8& n = *spec.normal;
        write_texture(dir / "normal.png", spec, {n[0], n[1], n[2], 255}, false);
        images.push_back({{"uri", "normal.png"}});
        material["normalTexture"] = {{"index", 2}, {"scale", spec.normal_scale}};
    }
    json extensions_used = {"KHR_materials_pbrSpecularGlossiness"};
    if (spec.metallic_roughness) {
        write_metallic_roughness(spec, dir, material, images, extensions_used);
    }
    json textures = json::array();
    for (size_t i = 0; i < images.size(); ++i) {
        textures.push_back({{"source", i}});
    }
    json samplers = json::array();
    if (spec.checker_alpha) {
        // NEAREST without mipmaps: each quadrant of the quad is exactly one texel.
        samplers.push_back({{"magFilter", GL_NEAREST}, {"minFilter", GL_NEAREST}});
        textures[0]["sampler"] = 0;
    }
    json gltf = {
        {"asset", {{"version", "2.0"}}},
        {"extensionsUsed", extensions_used},
        {"scene", 0},
        {"scenes", {{{"nodes", {0}}}}},
        {"nodes", {{{"mesh", 0}}}},
        {"meshes", {{{"primitives", {{{"attributes", attributes}, {"indices", indices}, {"material", 0}}}}}}},
        {"materials", {material}},
        {"textures", textures},
        {"images", images},
        {"buffers", {{{"uri", "quad.bin"}, {"byteLength", buffer.bytes.size()}}}},
        {"bufferViews", buffer.views},
        {"accessors", buffer.accessors}};
    if (!samplers.empty()) {
        gltf["samplers"] = samplers;
    }
    if (extensions_used.empty()) {
        gltf.erase("extensionsUsed");
    }
    const std::filesystem::path file = dir / "quad.gltf";
    std::ofstream(file) << gltf.dump(1);
    return file;
}

scene::SceneConfig base_config() {
    scene::SceneConfig config;
    config.directional.reset();
    config.points.clear();
    config.spot.reset();
    // 60 degrees from 2.2 away shows [-1.27, 1.27]: the quad fills 79% of the frame, with
    // background around it for the edge, mask and blend checks.
    config.camera.position = {0.0f, 0.0f, 2.2f};
    config.camera.target = {0.0f, 0.0f, 0.0f};
    config.camera.fov_deg = 60.0f;
    config.camera.near_plane = 0.1f;
    config.camera.far_plane = 10.0f;
    config.camera.orbit.reset();
    config.background = {0.1f, 0.2f, 0.3f};
    config.shininess = 32.0f;
    config.light_cubes = false;
    config.has_camera = true;
    config.has_lights = true;
    return config;
}

glm::dvec3 tangent_space_normal(const QuadSpec& spec) {
    if (!spec.normal) {
        return {0.0, 0.0, 1.0};
    }
    glm::dvec3 n;
    for (int c = 0; c < 3; ++c) {
        n[c] = (*spec.normal)[size_t(c)] / 255.0 * 2.0 - 1.0;
    }
    n.x *= spec.normal_scale;
    n.y *= spec.normal_scale;
    return glm::normalize(n);
}

ExpectedImage expect_quad(const QuadSpec& spec, const scene::SceneConfig& config, uint32_t width,
                          uint32_t height, bool flip_back_normal) {
    const glm::dvec3 background(config.background);
    const glm::dvec3 ks = glm::dvec3(srgb8_to_linear(spec.specular[0]), srgb8_to_linear(spec.specular[1]),
                                     srgb8_to_linear(spec.specular[2])) *
                          glm::dvec3(spec.specular_factor);
    const glm::dvec3 normal = quad_tbn(spec) * tangent_space_normal(spec);

    // Where the ray through image point (x, y) meets the plane z = 0, and which region it is in
    // (-1 off the quad, else the texel quadrant that matters).
    auto trace = [&](double x, double y, glm::dvec3& hit) {
        const Ray ray = pixel_ray(config.camera, width, height, x, y);
        hit = ray.origin - ray.direction * (ray.origin.z / ray.direction.z);
        const bool inside = std::abs(hit.x) < 1.0 && std::abs(hit.y) < 1.0;
        return inside ? quadrant(spec, quad_uv(spec, {hit.x, hit.y})) : -1;
    };

    ExpectedImage expected{width, height, std::vector<ExpectedPixel>(size_t(width) * height)};
    for (uint32_t y = 0; y < height; ++y) {
        for (uint32_t x = 0; x < width; ++x) {
            ExpectedPixel& pixel = expected.pixels[size_t(y) * width + x];
            const int region = trace(x + 0.5, y + 0.5, pixel.hit);
            pixel.on_quad = region >= 0;
            // Checked only when the square 2 pixels around the centre lies in one region.
            pixel.checked = true;
            for (int corner = 0; corner < 4; ++corner) {
                glm::dvec3 ignored;
                const double dx = corner % 2 ? BORDER_PIXELS : -BORDER_PIXELS;
                const double dy = corner / 2 ? BORDER_PIXELS : -BORDER_PIXELS;
                pixel.checked = pixel.checked && trace(x + 0.5 + dx, y + 0.5 + dy, ignored) == region;
            }

            glm::dvec3 color = background;
            const bool back_face = config.camera.position.z < 0.0f;
            if (pixel.on_quad && (spec.double_sided || !back_face)) {
                const Rgba8 texel = diffuse_texel(spec, region);
                const double alpha = texel[3] / 255.0 * spec.diffuse_factor.a;
                SurfaceSample surface;
                surface.position = pixel.hit;
                surface.normal = back_face && flip_back_normal ? -normal : normal;
                surface.kd = glm::dvec3(srgb8_to_linear(texel[0]), srgb8_to_linear(texel[1]),
                                        srgb8_to_linear(texel[2])) *
                             glm::dvec3(spec.diffuse_factor);
                surface.ks = ks;
                surface.shininess = config.shininess.value_or(32.0f);
                if (spec.metallic_roughness) {
                    metallic_roughness_inputs(spec, surface);
                }
                // A fixed-point attachment clamps the fragment's colour before blending.
                const glm::dvec3 lit = glm::clamp(shade(config, surface) + emission(spec), 0.0, 1.0);
                if (spec.alpha_mode == "BLEND") {
                    color = alpha * lit + (1.0 - alpha) * background;
                } else if (spec.alpha_mode != "MASK" || alpha >= spec.alpha_cutoff) {
                    color = lit;
                }
            }
            pixel.rgb = {srgb8(color.r), srgb8(color.g), srgb8(color.b)};
        }
    }
    return expected;
}

std::string Comparison::describe() const {
    std::ostringstream out;
    out << over << " of " << checked << " checked pixels off by more than the tolerance; worst " << worst
        << " at (" << worst_x << ", " << worst_y << "): got " << got[0] << "," << got[1] << "," << got[2]
        << " want " << want[0] << "," << want[1] << "," << want[2];
    return out.str();
}

Comparison compare(const image::Rgba8Image& image, const ExpectedImage& expected, int tolerance) {
    Comparison result;
    EXPECT_EQ(image.width, expected.width);
    EXPECT_EQ(image.height, expected.height);
    if (image.width != expected.width || image.height != expected.height) {
        return result;
    }
    for (uint32_t y = 0; y < image.height; ++y) {
        for (uint32_t x = 0; x < image.width; ++x) {
            const ExpectedPixel& want = expected.at(x, y);
            if (!want.checked) {
                continue;
            }
            const uint8_t* got = &image.pixels[(size_t(y) * image.width + x) * 4];
            int error = 0;
            for (int c = 0; c < 3; ++c) {
                error = std::max(error, std::abs(int(got[c]) - want.rgb[size_t(c)]));
            }
            ++result.checked;
            result.over += error > tolerance ? 1 : 0;
            if (error > result.worst || result.checked == 1) {
                result.worst = error;
                result.worst_x = x;
                result.worst_y = y;
                result.got = {got[0], got[1], got[2]};
                result.want = want.rgb;
            }
        }
    }
    return result;
}

double mean_on_quad(const image::Rgba8Image& image, const ExpectedImage& expected) {
    double sum = 0.0;
    size_t count = 0;
    for (size_t i = 0; i < expected.pixels.size(); ++i) {
        if (expected.pixels[i].checked && expected.pixels[i].on_quad) {
            sum += image.pixels[i * 4] + image.pixels[i * 4 + 1] + image.pixels[i * 4 + 2];
            count += 3;
        }
    }
    return count ? sum / double(count) : 0.0;
}

ScratchDir::ScratchDir() {
    std::string name = current_test_name();
    std::replace(name.begin(), name.end(), '/', '_');
    path_ = std::filesystem::temp_directory_path() /
            ("vkphong_lighting_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
}

ScratchDir::~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
}

QuadSession::QuadSession(const std::filesystem::path& gltf, const scene::SceneConfig& config,
                         std::atomic<uint32_t>& validation_messages, uint32_t size,
                         VkSampleCountFlagBits samples)
    : scene_{scene::load_gltf(gltf, scene::LoadOptions{}), config, {}},
      frames_(scene_, scene::DebugView::None, {size, size}, validation_messages, samples) {}

image::Rgba8Image QuadSession::render(const scene::SceneConfig& config, const std::string& label) {
    EXPECT_EQ(config.shininess, scene_.config.shininess) << "the shininess override is fixed at upload";
    image::Rgba8Image image = frames_.draw(config, scene::DebugView::None, 0.0);
    if (const char* keep = std::getenv("VKPHONG_TEST_KEEP"); keep && *keep) {
        const std::filesystem::path dir = std::filesystem::temp_directory_path() / "vkphong_lighting";
        std::filesystem::create_directories(dir);
        image::write_png(dir / (current_test_name() + "_" + label + ".png"), image);
    }
    return image;
}

} // namespace lighting
