#include "lighting_reference.h"

#include <algorithm>
#include <cmath>

namespace lighting {
namespace {

glm::dvec3 to_d(const glm::vec3& v) {
    return glm::dvec3(v);
}

double attenuation(const scene::Attenuation& k, double distance) {
    return 1.0 / (k.constant + k.linear * distance + k.quadratic * distance * distance);
}

// glTF 2.0's BRDF (Appendix B) under one light of irradiance pi * diffuse * N.L, plus the ambient
// term ambient * base colour * occlusion.
glm::dvec3 pbr_light_term(const scene::SceneConfig& config, const SurfaceSample& s, glm::dvec3 to_light,
                          glm::dvec3 ambient, glm::dvec3 diffuse, double cone) {
    constexpr double pi = 3.14159265358979323846;
    const glm::dvec3 view = glm::normalize(to_d(config.camera.position) - s.position);
    const glm::dvec3 half = glm::normalize(to_light + view);
    const double n_dot_l = std::max(glm::dot(s.normal, to_light), 0.0);
    const double n_dot_v = std::abs(glm::dot(s.normal, view));
    const double n_dot_h = glm::dot(s.normal, half);
    const double v_dot_h = std::abs(glm::dot(view, half));
    const double metallic = std::clamp(s.metallic, 0.0, 1.0);
    const double roughness = std::clamp(s.roughness, 0.0, 1.0);
    const double alpha = std::max(roughness * roughness, 1e-3);
    const double a2 = alpha * alpha;

    const glm::dvec3 c_diff = s.base_color * (1.0 - metallic);
    const glm::dvec3 f0 = s.dielectric_f0 * (1.0 - metallic) + s.base_color * metallic;
    const double f90 = s.specular_weight * (1.0 - metallic) + metallic;
    const glm::dvec3 fresnel = f0 + (glm::dvec3(f90) - f0) * std::pow(std::max(1.0 - v_dot_h, 0.0), 5.0);
    const double d_term = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
    const double distribution = n_dot_h > 0.0 ? a2 / (pi * d_term * d_term) : 0.0;
    // Smith's separable masking-shadowing, each direction's G1 divided by its 2 |N.X|.
    auto g1_over = [a2](double n_dot_x) {
        return 1.0 / (n_dot_x + std::sqrt(a2 + (1.0 - a2) * n_dot_x * n_dot_x));
    };
    const double visibility = g1_over(n_dot_l) * g1_over(n_dot_v);
    const glm::dvec3 brdf = (1.0 - fresnel) * c_diff / pi + fresnel * distribution * visibility;
    return ambient * s.base_color * s.occlusion + cone * pi * diffuse * n_dot_l * brdf;
}

// One light's ambient + cone * (diffuse + specular); `to_light` is L, unit.
glm::dvec3 light_term(const scene::SceneConfig& config, const SurfaceSample& s, glm::dvec3 to_light,
                      glm::dvec3 ambient, glm::dvec3 diffuse, glm::dvec3 specular, double cone) {
    if (config.shading == scene::Shading::Pbr) {
        return pbr_light_term(config, s, to_light, ambient, diffuse, cone);
    }
    const glm::dvec3 view = glm::normalize(to_d(config.camera.position) - s.position);
    const double n_dot_l = glm::dot(s.normal, to_light);
    double highlight = 0.0;
    if (config.shading == scene::Shading::Blinn) {
        highlight = std::max(glm::dot(s.normal, glm::normalize(to_light + view)), 0.0);
    } else {
        // reflect(-L, N) written out, so the reference does not borrow glm's convention.
        const glm::dvec3 reflected = 2.0 * n_dot_l * s.normal - to_light;
        highlight = std::max(glm::dot(view, reflected), 0.0);
    }
    const double spec = std::pow(highlight, s.shininess);
    return ambient * s.kd + cone * (diffuse * std::max(n_dot_l, 0.0) * s.kd + specular * spec * s.ks);
}

} // namespace

double srgb_to_linear(double encoded) {
    return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

double linear_to_srgb(double linear) {
    return linear <= 0.0031308 ? linear * 12.92 : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

int srgb8(double linear) {
    return static_cast<int>(std::lround(linear_to_srgb(std::clamp(linear, 0.0, 1.0)) * 255.0));
}

SpotPose spot_pose(const scene::SceneConfig& config) {
    const scene::SpotConfig& spot = *config.spot;
    if (spot.follow_camera) {
        return {to_d(config.camera.position),
                glm::normalize(to_d(config.camera.target) - to_d(config.camera.position))};
    }
    return {to_d(spot.position), glm::normalize(to_d(spot.direction))};
}

double spot_cone(const scene::SpotConfig& spot, const SpotPose& pose, glm::dvec3 point) {
    const glm::dvec3 to_light = glm::normalize(pose.position - point);
    const double theta = glm::dot(to_light, -pose.direction);
    const double inner = std::cos(glm::radians(double(spot.cutoff_deg)));
    const double outer = std::cos(glm::radians(double(spot.outer_cutoff_deg)));
    return std::clamp((theta - outer) / (inner - outer), 0.0, 1.0);
}

glm::dvec3 shade(const scene::SceneConfig& config, const SurfaceSample& s) {
    glm::dvec3 color(0.0);
    if (const auto& light = config.directional) {
        color += light_term(config, s, glm::normalize(-to_d(light->direction)), to_d(light->ambient),
                            to_d(light->diffuse), to_d(light->specular), 1.0);
    }
    for (const scene::PointConfig& light : config.points) {
        const glm::dvec3 to_light = to_d(light.position) - s.position;
        const double distance = glm::length(to_light);
        color += attenuation(light.attenuation, distance) *
                 light_term(config, s, to_light / distance, to_d(light.ambient), to_d(light.diffuse),
                            to_d(light.specular), 1.0);
    }
    if (config.spot && config.spot->on) {
        const scene::SpotConfig& spot = *config.spot;
        const SpotPose pose = spot_pose(config);
        const glm::dvec3 to_light = pose.position - s.position;
        const double distance = glm::length(to_light);
        color += attenuation(spot.attenuation, distance) *
                 light_term(config, s, to_light / distance, to_d(spot.ambient), to_d(spot.diffuse),
                            to_d(spot.specular), spot_cone(spot, pose, s.position));
    }
    return color;
}

Ray pixel_ray(const scene::CameraConfig& camera, uint32_t width, uint32_t height, double x, double y) {
    const glm::dvec3 eye = to_d(camera.position);
    const glm::dvec3 forward = glm::normalize(to_d(camera.target) - eye);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, to_d(camera.up)));
    const glm::dvec3 up = glm::cross(right, forward);
    const double tan_half = std::tan(glm::radians(double(camera.fov_deg)) / 2.0);
    const double aspect = double(width) / double(height);
    const double ndc_x = 2.0 * x / width - 1.0;
    const double ndc_y = 2.0 * y / height - 1.0; // +1 at the bottom row: image rows grow downward
    const glm::dvec3 direction = forward + right * (ndc_x * tan_half * aspect) - up * (ndc_y * tan_half);
    return {eye, glm::normalize(direction)};
}

} // namespace lighting
