// The one definition of everything GLSL and C++ must agree on: descriptor sets and bindings,
// vertex attribute locations, limits, and the std140 uniform blocks. Included by the shaders
// (GL_GOOGLE_include_directive) and by C++, where static_asserts pin the std140 offsets.
// std140 rule kept throughout: no bare vec3 members; vec4s carry an extra scalar in w.
#ifndef VKPHONG_INTERFACE_H
#define VKPHONG_INTERFACE_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace gpu {
using vec4 = glm::vec4;
using mat4 = glm::mat4;
#define VKPHONG_CONST constexpr uint32_t
#else
#define VKPHONG_CONST const uint
#endif

VKPHONG_CONST MAX_POINT_LIGHTS = 16; // a varying per light in tangent space: 16 fits 128 components
VKPHONG_CONST FRAMES_IN_FLIGHT = 2;

// Set 0: per frame in flight, written once per frame, never re-pointed.
VKPHONG_CONST SET_FRAME = 0;
VKPHONG_CONST BINDING_CAMERA = 0;
VKPHONG_CONST BINDING_DIRECTIONAL = 1;
VKPHONG_CONST BINDING_POINTS = 2;
VKPHONG_CONST BINDING_SPOT = 3;
// Skinning (shaders_glsl/skinning.glsl, render/joint_buffer.h): storage buffers read only by the
// skinned pipelines. The joint matrices are this frame's; the skin vertices are the model's.
VKPHONG_CONST BINDING_JOINTS = 4;        // mat4 per joint, every skin's (scene::Skin::first_matrix)
VKPHONG_CONST BINDING_SKIN_VERTICES = 5; // scene::SkinVertex per vertex, indexed by gl_VertexIndex

// Set 2: shadows (src/render/shadow_maps.h). The lit pipelines see all three bindings; the depth
// passes that fill the maps see only the block.
VKPHONG_CONST SET_SHADOW = 2;
VKPHONG_CONST BINDING_SHADOW = 0;     // ShadowBlock
VKPHONG_CONST BINDING_SHADOW_MAPS = 1; // depth array: layer SHADOW_VIEW_DIRECTIONAL, then SHADOW_VIEW_SPOT while the spot casts
VKPHONG_CONST BINDING_POINT_SHADOW_MAPS = 2; // cube array of linear distance: cube i is point light i

// Shadow views: ShadowBlock.views[i], and the layer each one renders (gl_InstanceIndex of its draws).
VKPHONG_CONST SHADOW_VIEW_DIRECTIONAL = 0;
VKPHONG_CONST SHADOW_VIEW_SPOT = 1;
VKPHONG_CONST SHADOW_VIEWS = 2;
// A point light's cube face f renders with gl_InstanceIndex SHADOW_VIEWS + 6 * light + f.
VKPHONG_CONST CUBE_FACES = 6;

// Set 3: image-based light (src/render/environment.h), read by PBR pipelines with SPEC_ENVIRONMENT.
// Cube maps are cube arrays of one cube (the shadow cubes' view type), sampled at layer 0.
VKPHONG_CONST SET_ENVIRONMENT = 3;
VKPHONG_CONST BINDING_IRRADIANCE_MAP = 0;  // the cosine-weighted mean radiance around each direction
VKPHONG_CONST BINDING_PREFILTERED_MAP = 1; // radiance prefiltered by GGX: mip m has roughness m / (mips - 1)
VKPHONG_CONST BINDING_BRDF_LUT = 2;        // (N.V, roughness) -> split-sum scale, bias, diffuse Fresnel
// The preprocessing pass (shaders_glsl/environment.comp) has a set of its own.
VKPHONG_CONST BINDING_ENV_SOURCE = 0; // the equirectangular image with its mips
VKPHONG_CONST BINDING_ENV_TARGET = 1; // rgba16f image array: the level being written
VKPHONG_CONST ENV_PASS_IRRADIANCE = 0;
VKPHONG_CONST ENV_PASS_PREFILTER = 1;
VKPHONG_CONST ENV_PASS_BRDF_LUT = 2;

// Set 1: per material.
VKPHONG_CONST SET_MATERIAL = 1;
VKPHONG_CONST BINDING_MATERIAL = 0;
VKPHONG_CONST BINDING_DIFFUSE_MAP = 1;
VKPHONG_CONST BINDING_SPECULAR_MAP = 2;
VKPHONG_CONST BINDING_NORMAL_MAP = 3;
VKPHONG_CONST BINDING_EMISSIVE_MAP = 4;
// Read by PBR shading only (SHADING_PBR); Phong and Blinn never sample them.
VKPHONG_CONST BINDING_OCCLUSION_MAP = 5;          // r = occlusion, linear
VKPHONG_CONST BINDING_METALLIC_ROUGHNESS_MAP = 6; // MATERIAL_SPECULAR_COLOR: g roughness, b metallic
VKPHONG_CONST BINDING_SPECULAR_STRENGTH_MAP = 7;  // MATERIAL_SPECULAR_COLOR: a = KHR_materials_specular's strength

// Vertex attributes (one interleaved binding, scene::Vertex).
VKPHONG_CONST ATTR_POSITION = 0;
VKPHONG_CONST ATTR_NORMAL = 1;
VKPHONG_CONST ATTR_UV0 = 2;
VKPHONG_CONST ATTR_UV1 = 3;
VKPHONG_CONST ATTR_TANGENT = 4; // xyz tangent, w = bitangent sign (glTF convention)
VKPHONG_CONST ATTR_COLOR = 5;

// Specialization constant ids. Every choice that is the same for a whole draw is one, so the
// compiled shader holds only the path taken: lavapipe runs both sides of a branch on a uniform
// value (it masks lanes instead of jumping), so a uniform branch costs as much as both paths.
VKPHONG_CONST SPEC_ALPHA_MASK = 0;   // bool: discard below alpha_cutoff (off keeps early depth)
VKPHONG_CONST SPEC_POINT_LIGHTS = 1; // point lights lit this frame: loops unroll and the unused
                                     // tangent-space varyings are never interpolated
VKPHONG_CONST SPEC_DEBUG_VIEW = 2;   // DEBUG_*: the world-space TBN varyings exist only in debug views
VKPHONG_CONST SPEC_SHADING = 3;      // SHADING_*
VKPHONG_CONST SPEC_LIGHT_KINDS = 4;  // LIGHT_* bits: the directional light and the spotlight
VKPHONG_CONST SPEC_MATERIAL = 5;     // MATERIAL_* bits of the draw's material
VKPHONG_CONST SPEC_SHADOW_PASS = 6;  // bool: phong.vert projects into a shadow view (the depth pass)
VKPHONG_CONST SPEC_SHADOWS = 7;      // LIGHT_* bits: the lights whose shadow maps the lit pass reads
VKPHONG_CONST SPEC_SKIN_INFLUENCES = 8; // 0 (not skinned), 4 or 8: joints per vertex phong.vert blends
VKPHONG_CONST SPEC_ENVIRONMENT = 9;     // bool: PBR adds the image-based light of set 3

// SPEC_LIGHT_KINDS bits
VKPHONG_CONST LIGHT_DIRECTIONAL = 1;
VKPHONG_CONST LIGHT_SPOT = 2;
VKPHONG_CONST LIGHT_POINT = 4; // SPEC_SHADOWS only: the point lights cast (SPEC_POINT_LIGHTS says how many are lit)

// SPEC_SHADING
VKPHONG_CONST SHADING_PHONG = 0;
VKPHONG_CONST SHADING_BLINN = 1;
VKPHONG_CONST SHADING_PBR = 2;
// SPEC_DEBUG_VIEW
VKPHONG_CONST DEBUG_NONE = 0;
VKPHONG_CONST DEBUG_NORMALS = 1;
VKPHONG_CONST DEBUG_TANGENTS = 2;
VKPHONG_CONST DEBUG_UV = 3;
VKPHONG_CONST DEBUG_DIFFUSE = 4;
VKPHONG_CONST DEBUG_SPECULAR = 5;
VKPHONG_CONST DEBUG_LIGHTING = 6;
VKPHONG_CONST DEBUG_SHADOW = 7;   // the shadow visibility term: r directional, g spot, all three times the points'
VKPHONG_CONST DEBUG_VIEW_COUNT = 8; // DEBUG_NONE included

// SPEC_MATERIAL bits
VKPHONG_CONST MATERIAL_METALLIC_ROUGHNESS = 1;     // specular map: glTF core, g = roughness, b = metallic
                                                   // (linear); otherwise rgb = Ks (sRGB)
VKPHONG_CONST MATERIAL_GLOSS_IN_SPECULAR_ALPHA = 2; // specular map's alpha = glossiness
VKPHONG_CONST MATERIAL_DOUBLE_SIDED = 4;           // back faces are lit on their own side
VKPHONG_CONST MATERIAL_NO_NORMAL_MAP = 8;          // no normal map: skip the sample, use the vertex normal
VKPHONG_CONST MATERIAL_EMISSIVE_MAP = 16;          // an emissive map to sample (else the factor alone)
VKPHONG_CONST MATERIAL_UV_TRANSFORM = 32;          // some slot has a KHR_texture_transform; without
                                                   // one, slots on the same uv set share coordinates
                                                   // and their derivatives
VKPHONG_CONST MATERIAL_NORMAL_IN_SPECULAR_MAP = 64; // metallic-roughness packed with the normal map:
                                                   // rg = normal xy, b = roughness, a = metallic
VKPHONG_CONST MATERIAL_EXPLICIT_SHININESS = 128;   // Phong inputs (OBJ/MTL): the exponent is
                                                   // MaterialBlock.shininess, not derived from a map
VKPHONG_CONST MATERIAL_UV1_SHIFT = 8;              // bits 8-14: slot s reads TEXCOORD_1 (bit 8 + s)
VKPHONG_CONST MATERIAL_SPECULAR_COLOR = 1u << 15;  // PBR: a dielectric with a specular colour (KHR_materials_specular,
                                                   // MTL's Ks): the specular map's rgb is it, metallic and
                                                   // roughness have their own map
VKPHONG_CONST MATERIAL_OCCLUSION_MAP = 1u << 16;   // PBR: an occlusion map to sample (else no occlusion)

// Texture slots inside MaterialBlock.uv_transform and the uv-set bits of SPEC_MATERIAL.
VKPHONG_CONST SLOT_DIFFUSE = 0;
VKPHONG_CONST SLOT_SPECULAR = 1;
VKPHONG_CONST SLOT_NORMAL = 2;
VKPHONG_CONST SLOT_EMISSIVE = 3;
VKPHONG_CONST SLOT_OCCLUSION = 4;
VKPHONG_CONST SLOT_METALLIC_ROUGHNESS = 5;
VKPHONG_CONST SLOT_SPECULAR_STRENGTH = 6;
VKPHONG_CONST TEXTURE_SLOTS = 7;

struct CameraBlock {
    mat4 view;
    mat4 projection;
    vec4 position; // xyz world position
};

struct DirectionalBlock {
    vec4 direction; // xyz towards the scene (as the original)
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
};

struct PointLight {
    vec4 position; // xyz world
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    vec4 attenuation; // x Kc, y Kl, z Kq
};

// How many of the lights are lit is the pipeline's SPEC_POINT_LIGHTS, not uniform data.
struct PointLightsBlock {
    PointLight lights[MAX_POINT_LIGHTS];
};

struct SpotBlock {
    vec4 position;  // xyz world
    vec4 direction; // xyz where it points
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    vec4 attenuation; // x Kc, y Kl, z Kq
    vec4 cone;        // x cos(inner cutoff), y cos(outer cutoff)
};

struct MaterialBlock {
    vec4 diffuse_factor;  // rgba, linear
    vec4 specular_factor; // rgb Ks factor; w KHR_materials_specular's specularFactor (PBR)
    vec4 emissive_factor; // rgb
    float glossiness_factor;  // KHR_materials_pbrSpecularGlossiness
    float normal_scale;       // normalTexture.scale: multiplies the sampled normal's xy
    float alpha_cutoff;       // alphaMode MASK
    float metallic_factor;    // metallic-roughness workflow
    float roughness_factor;   // metallic-roughness workflow
    float shininess_override; // the scene file's material.shininess; <= 0: none
    float shininess;          // MATERIAL_EXPLICIT_SHININESS: the specular exponent (MTL Ns)
    float occlusion_strength; // occlusionTexture.strength (PBR)
    vec4 specular_color;      // PBR: rgb KHR_materials_specular's specularColorFactor, w the dielectric
                              // F0 of KHR_materials_ior's ior, ((ior - 1) / (ior + 1))^2
    vec4 uv_transform[TEXTURE_SLOTS * 2]; // per slot two rows of the 2x3 KHR_texture_transform matrix
};

// One light's shadow view: world to the map's clip space (Vulkan: y down, depth 0..1).
struct ShadowView {
    mat4 view_projection;
    vec4 texel; // a texel's world size at distance d from the light is x + y * d (orthographic:
                // y = 0; perspective: x = 0); the normal offset is scaled by it
};

struct ShadowBlock {
    ShadowView views[SHADOW_VIEWS];
    vec4 pcf;    // x PCF tap spacing in texels (the filter radius), y normal offset in texels,
                 // z 1 / map size
    vec4 points[MAX_POINT_LIGHTS]; // xyz a casting point light's position, w 1 / its map's far
                                   // distance (a cube texel holds distance * w)
    vec4 point_map; // x 1 / cube face size, y slope bias in texels (scene::shadow_slope_bias)
};

// Push constants for lit geometry: the model matrix and its normal matrix.
struct DrawPush {
    mat4 model;
    vec4 normal_matrix[3]; // columns of transpose(inverse(mat3(model))); [0].w = sign of det(model);
                           // [1].w = a skinned draw's first joint matrix, [2].w = what it adds to
                           // gl_VertexIndex to index its skin vertices (both exact as floats)
};

// Push constants of the environment's preprocessing pass.
struct EnvironmentPush {
    vec4 pass; // x ENV_PASS_*, y the prefiltered level's roughness, z the source level the irradiance
               // pass sums, w the solid angle of a target texel (the prefilter's finest source level)
};

// Push constants for the unlit light cubes.
struct CubePush {
    mat4 model;
    vec4 color;
};

#ifdef __cplusplus
// std140 sizes worked out by hand (vec4 = 16 bytes, arrays of vec4 at stride 16); the test
// tests/unit/interface/ also checks every offset against glslang's reflection of the shaders.
static_assert(sizeof(CameraBlock) == 144);
static_assert(sizeof(DirectionalBlock) == 64);
static_assert(sizeof(PointLight) == 80);
static_assert(sizeof(PointLightsBlock) == MAX_POINT_LIGHTS * 80);
static_assert(sizeof(SpotBlock) == 112);
static_assert(sizeof(MaterialBlock) == 96 + TEXTURE_SLOTS * 2 * 16);
static_assert(sizeof(DrawPush) == 112 && sizeof(DrawPush) <= 128); // 128: guaranteed push-constant space
static_assert(sizeof(CubePush) == 80);
static_assert(sizeof(EnvironmentPush) == 16);
static_assert(sizeof(ShadowView) == 80);
static_assert(sizeof(ShadowBlock) == SHADOW_VIEWS * 80 + 16 + MAX_POINT_LIGHTS * 16 + 16);
} // namespace gpu
#endif
#endif
