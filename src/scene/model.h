// scene::Model: what the loader produces and the renderer uploads. Pure CPU data, no Vulkan.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "base/pixel_bytes.h"
#include "scene/animation.h"
#include "scene/morph_targets.h"

namespace scene {

// One interleaved vertex; attribute locations are gpu::ATTR_* in shaders_glsl/interface.h.
struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec2 uv0{0.0f};
    glm::vec2 uv1{0.0f};
    // xyz tangent, w = handedness: bitangent = cross(normal, tangent.xyz) * w. glTF convention:
    // the normal map's +Y (green) points toward image-up, i.e. toward decreasing V.
    glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};
    glm::vec4 color{1.0f}; // COLOR_0, multiplies the diffuse
};

// The skin attributes of one vertex (JOINTS_0/1, WEIGHTS_0/1), in the layout skinning.glsl
// reads from its storage buffer: joints as 16-bit pairs (the low half first), weights as floats
// summing to one. Influences past the primitive's Primitive::skin_influences are zero.
struct SkinVertex {
    uint16_t joints[8] = {};
    float weights[8] = {};
};
static_assert(sizeof(SkinVertex) == 48);

enum class Filter { Nearest, Linear };
enum class Wrap { Repeat, ClampToEdge, MirroredRepeat };

struct Sampler {
    Filter mag_filter = Filter::Linear;
    Filter min_filter = Filter::Linear;
    Filter mip_filter = Filter::Linear;
    bool use_mipmaps = true; // false for glTF's NEAREST / LINEAR minFilter
    Wrap wrap_s = Wrap::Repeat;
    Wrap wrap_t = Wrap::Repeat;
};

// A decoded image, always RGBA8. The renderer makes an sRGB view and/or a linear one
// depending on how materials use it.
struct Image {
    std::string name;   // glTF name, else the URI, else "image N"
    std::string source; // "file foo.png", "data: URI", "bufferView 3", "fallback"
    uint32_t width = 1;
    uint32_t height = 1;
    base::PixelBytes rgba; // width * height * 4 bytes
    bool used_as_srgb = false;
    bool used_as_linear = false;
    // Mip levels 1..N for each use, built with the decode (scene/mipmaps.h); empty when unused.
    base::PixelBytes srgb_mips;
    base::PixelBytes linear_mips;
};

struct Texture {
    uint32_t image = 0;
    Sampler sampler;
};

// A material's use of one texture; texture < 0 means "none" (a neutral 1x1 is bound).
struct TextureRef {
    int texture = -1;
    uint32_t texcoord = 0; // 0 or 1
    // KHR_texture_transform as the 2x3 affine matrix applied to (u, v, 1): rows r0, r1.
    glm::vec3 transform_row0{1.0f, 0.0f, 0.0f};
    glm::vec3 transform_row1{0.0f, 1.0f, 0.0f};
    bool valid() const { return texture >= 0; }
};

enum class AlphaMode { Opaque, Mask, Blend };

// Which glTF material model the Phong inputs came from (docs/lighting.md, "From glTF materials to Phong inputs").
enum class SpecularWorkflow {
    SpecularGlossiness, // KHR_materials_pbrSpecularGlossiness: specular map rgb = Ks, a = glossiness
    SpecularExtension,  // KHR_materials_specular: specular map rgb = Ks
    MetallicRoughness,  // core: specular map = metallicRoughnessTexture (g roughness, b metallic)
    Phong,              // OBJ/MTL: Kd, Ks (specular map rgb = Ks) and an explicit exponent (shininess)
};

struct Material {
    std::string name;
    SpecularWorkflow workflow = SpecularWorkflow::MetallicRoughness;
    glm::vec4 diffuse_factor{1.0f};  // Kd factor, linear RGBA
    glm::vec3 specular_factor{1.0f}; // Ks factor (spec-gloss and specular extension)
    float glossiness_factor = 1.0f;  // spec-gloss
    float shininess = 32.0f;         // Phong: the specular exponent (MTL Ns)
    float metallic_factor = 1.0f;
    float roughness_factor = 1.0f;
    glm::vec3 emissive_factor{0.0f};
    float normal_scale = 1.0f;
    TextureRef diffuse;  // sRGB
    TextureRef specular; // sRGB for SpecularGlossiness/SpecularExtension, linear for MetallicRoughness
    TextureRef normal;   // linear
    TextureRef emissive; // sRGB
    // Read by PBR shading only (docs/lighting.md, "Physically based shading").
    TextureRef occlusion;          // linear, r = occlusion
    float occlusion_strength = 1.0f;
    TextureRef metallic_roughness; // SpecularExtension: g roughness, b metallic (MetallicRoughness has it in `specular`)
    TextureRef specular_strength;  // KHR_materials_specular specularTexture: a = strength (linear)
    glm::vec3 specular_color{1.0f}; // KHR_materials_specular specularColorFactor
    float specular_weight = 1.0f;   // KHR_materials_specular specularFactor
    float ior = 1.5f;               // KHR_materials_ior
    bool gloss_in_specular_alpha = false; // spec-gloss texture's alpha is glossiness
    AlphaMode alpha_mode = AlphaMode::Opaque;
    float alpha_cutoff = 0.5f;
    bool double_sided = false;
};

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    glm::vec3 center() const { return (min + max) * 0.5f; }
    float radius() const { return glm::length(max - min) * 0.5f; }
};

// A triangle list inside the model's shared vertex and index arrays.
struct Primitive {
    uint32_t first_index = 0;
    uint32_t index_count = 0;
    int32_t vertex_offset = 0; // added to each index (vkCmdDrawIndexed's vertexOffset)
    uint32_t vertex_count = 0;
    uint32_t material = 0; // index into Model::materials (the loader adds a default material if needed)
    Bounds bounds;         // object space, over the vertices the indices use
    bool tangents_generated = false; // false: read from TANGENT (or not needed)
    bool tangents_from_file = false; // TANGENT was read (and not replaced by generated ones)
    int32_t morph = -1;              // index into Model::morphs; -1: no morph targets
    uint32_t skin_influences = 0;    // 0, 4 (JOINTS_0) or 8 (JOINTS_0 and _1): Model::skin_vertices
    std::string mesh_name;
};

// One draw: a primitive placed by its node's world matrix.
struct Draw {
    uint32_t primitive = 0;
    glm::mat4 world{1.0f};
    bool mirrored = false; // negative determinant: winding flipped (counter-clockwise becomes clockwise)
    uint32_t node = 0;
    int32_t skin = -1; // Rig::skins index: drawn by its joints, `world` is then the identity
};

enum class LightType { Directional, Point, Spot };

// KHR_lights_punctual, already placed in world space.
struct Light {
    LightType type = LightType::Point;
    std::string name;
    glm::vec3 color{1.0f}; // color * intensity
    glm::vec3 position{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f};
    float range = 0.0f; // 0: infinite
    float inner_cone_deg = 0.0f;
    float outer_cone_deg = 45.0f;
};

struct Camera {
    std::string name;
    glm::mat4 world{1.0f}; // camera looks down its local -Z, +Y up
    float yfov_deg = 45.0f;
    float znear = 0.1f;
    float zfar = 100.0f; // 0 for glTF's infinite projection; evaluated with a large far
};

// What the file is and what it declared (`vkphong info`); every loader fills it.
struct SourceInfo {
    std::string format; // "glTF" or "GLB" for the glTF loader, "OBJ" for the OBJ loader
    std::vector<std::string> extensions_used;     // as the file lists them (glTF extensionsUsed)
    std::vector<std::string> extensions_required; // glTF extensionsRequired
    // Compressed encodings the file uses, from this list in this order: "draco"
    // (KHR_draco_mesh_compression), "meshopt" (EXT_/KHR_meshopt_compression), "quantization"
    // (KHR_mesh_quantization), "webp" (EXT_texture_webp), "basisu" (KHR_texture_basisu).
    std::vector<std::string> compression;
};

struct Model {
    std::string path; // as given
    SourceInfo source;
    std::vector<Vertex> vertices;
    // Parallel to `vertices` up to the last skinned primitive's; empty without skin attributes.
    std::vector<SkinVertex> skin_vertices;
    std::vector<uint32_t> indices;
    std::vector<Primitive> primitives;
    std::vector<Draw> draws;
    std::vector<Material> materials;
    std::vector<Texture> textures;
    std::vector<Image> images;
    std::vector<Light> lights;
    std::vector<Camera> cameras;
    Bounds bounds; // world-space bounds of all draws (rest pose)
    Rig rig;       // node rest transforms and animations (scene/animation.h)
    std::vector<MorphTargets> morphs; // of the primitives with morph targets (Primitive::morph)
    uint32_t node_count = 0;
    uint32_t mesh_count = 0;
    std::vector<std::string> warnings; // each also printed as "warning: ..." by load_model
};

} // namespace scene
