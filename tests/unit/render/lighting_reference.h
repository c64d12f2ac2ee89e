// The shading definition (docs/lighting.md) re-derived on the CPU in double precision, plus the
// pixel-centre rays of a scene::CameraConfig: what the Lighting tests hold the shaders to. Written
// from the definition, not from phong.frag, so that a slip in the shader cannot hide in both.
#pragma once
#include <cstdint>

#include <glm/glm.hpp>

#include "scene/config/scene_config.h"

namespace lighting {

// One surface point as the shading definition sees it, in world space.
struct SurfaceSample {
    glm::dvec3 position{0.0};
    glm::dvec3 normal{0.0, 0.0, 1.0}; // unit: normal-mapped, and flipped for a back face
    glm::dvec3 kd{1.0};               // linear
    glm::dvec3 ks{1.0};               // linear
    double shininess = 32.0;
    // PBR shading (config.shading == Pbr): glTF's metallic-roughness inputs.
    glm::dvec3 base_color{1.0}; // linear
    double metallic = 0.0;
    double roughness = 1.0;
    double occlusion = 1.0;
    glm::dvec3 dielectric_f0{0.04}; // from KHR_materials_ior and KHR_materials_specular
    double specular_weight = 1.0;   // KHR_materials_specular's specular: the dielectric's F90
};

// The sRGB transfer functions (IEC 61966-2-1) on [0, 1].
double srgb_to_linear(double encoded);
double linear_to_srgb(double linear);
// What an R8G8B8A8_SRGB attachment stores for a linear value: clamped, encoded, rounded.
int srgb8(double linear);
// A texel of an sRGB texture as the sampler returns it.
inline double srgb8_to_linear(uint8_t code) {
    return srgb_to_linear(code / 255.0);
}

// Where the spot is and where it points this frame (the flashlight follows the camera).
struct SpotPose {
    glm::dvec3 position{0.0};
    glm::dvec3 direction{0.0, 0.0, -1.0}; // unit
};
SpotPose spot_pose(const scene::SceneConfig& config);

// the original's spot cone: clamp((theta - cos outer) / (cos inner - cos outer), 0, 1) with
// theta = dot(L, -direction): 1 inside the inner cone, 0 outside the outer one.
double spot_cone(const scene::SpotConfig& spot, const SpotPose& pose, glm::dvec3 point);

// The sum over the config's lights of ambient + diffuse + specular, linear RGB, unclamped: Phong or
// Blinn from kd, ks and shininess, or PBR (glTF 2.0 Appendix B) from the PBR inputs.
glm::dvec3 shade(const scene::SceneConfig& config, const SurfaceSample& surface);

struct Ray {
    glm::dvec3 origin{0.0};
    glm::dvec3 direction{0.0, 0.0, -1.0}; // unit
};

// The ray through image point (x, y) of a width x height target: pixel column i spans [i, i + 1],
// row 0 is the top, the vertical field of view is fov_deg and world up is camera.up.
Ray pixel_ray(const scene::CameraConfig& camera, uint32_t width, uint32_t height, double x, double y);

} // namespace lighting
