// Fitting the shadow views: what each map covers and how large one of its texels is in the world.
#include "scene/config/shadow_config.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

namespace scene {
namespace {

// Any unit vector perpendicular enough to `direction` to build a view basis with.
glm::vec3 up_for(const glm::vec3& direction) {
    return std::abs(direction.y) < 0.99f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(0.0f, 0.0f, 1.0f);
}

// The bounding sphere's radius, rounded up to the next of 8 steps per octave: the map's texel size
// then stays the same while bounds change a little (an animated caster), so edges do not crawl.
float quantised_radius(float radius) {
    return std::exp2(std::ceil(std::log2(std::max(radius, 1e-6f)) * 8.0f) / 8.0f);
}

// An orthographic view along `direction` covering the sphere (center, radius). The view depends on
// the scene alone, never on the camera, and its centre is snapped to whole texels in a basis fixed
// by the light, so a still light gives the same texel grid in every frame.
gpu::ShadowView directional_view(const Bounds& bounds, const glm::vec3& direction, uint32_t size) {
    const float radius = quantised_radius(bounds.radius());
    const glm::vec3 up = up_for(direction);
    const glm::vec3 right = glm::normalize(glm::cross(direction, up));
    const glm::vec3 true_up = glm::cross(right, direction);
    const float texel = 2.0f * radius / float(size);
    const glm::vec3 center = bounds.center();
    const glm::vec3 snapped = right * (std::round(glm::dot(center, right) / texel) * texel) +
                              true_up * (std::round(glm::dot(center, true_up) / texel) * texel) +
                              direction * glm::dot(center, direction);
    const glm::vec3 eye = snapped - direction * (2.0f * radius);
    // Half a texel of margin on each side keeps the snapped box around the whole sphere.
    const float half = radius + texel;
    glm::mat4 projection = glm::ortho(-half, half, -half, half, radius * 0.5f, radius * 3.5f);
    projection[1][1] *= -1.0f; // Vulkan clip space: y down
    gpu::ShadowView view{};
    view.view_projection = projection * glm::lookAt(eye, snapped, true_up);
    view.texel = glm::vec4(2.0f * half / float(size), 0.0f, 0.0f, 0.0f);
    return view;
}

// A perspective view from the spot light over its outer cone, with the PCF's reach to spare,
// clipped to the casters' bounding sphere.
gpu::ShadowView spot_view(const Bounds& bounds, const glm::vec3& position, const glm::vec3& direction,
                          float outer_deg, uint32_t size) {
    const float half_angle = glm::radians(std::min(outer_deg + 1.0f, 89.0f));
    const float radius = std::max(bounds.radius(), 1e-6f);
    const float distance = glm::length(bounds.center() - position);
    const float far_plane = distance + radius;
    const float near_plane = std::max(distance - radius, far_plane * 1e-3f);
    glm::mat4 projection = glm::perspective(2.0f * half_angle, 1.0f, near_plane, far_plane);
    projection[1][1] *= -1.0f;
    gpu::ShadowView view{};
    view.view_projection = projection * glm::lookAt(position, position + direction, up_for(direction));
    view.texel = glm::vec4(0.0f, 2.0f * std::tan(half_angle) / float(size), 0.0f, 0.0f);
    return view;
}

} // namespace

uint32_t point_face_size(const ShadowConfig& config, uint32_t casting) {
    uint32_t size = config.point_map_size;
    for (uint32_t lights = 4; lights < casting && size > MIN_SHADOW_MAP_SIZE; lights *= 2)
        size /= 2;
    return std::max(size, MIN_SHADOW_MAP_SIZE);
}

bool sphere_reaches_cube_face(const glm::vec3& offset, float radius, uint32_t face) {
    const uint32_t axis = face / 2;
    const float along = (face % 2 == 0 ? 1.0f : -1.0f) * offset[axis];
    for (uint32_t other = 0; other < 3; ++other)
        if (other != axis && along - std::abs(offset[other]) < -radius * std::numbers::sqrt2_v<float>)
            return false;
    return true;
}

float shadow_slope_bias(const ShadowConfig& config) {
    return config.bias + 1.5f * config.filter_radius + 1.0f;
}

gpu::ShadowBlock shadow_block(const ShadowConfig& config, const Bounds& bounds, const glm::vec3& directional,
                              const glm::vec3& spot_position, const glm::vec3& spot_direction,
                              float spot_outer_deg, const gpu::PointLightsBlock& points, uint32_t point_count) {
    gpu::ShadowBlock block{};
    block.views[gpu::SHADOW_VIEW_DIRECTIONAL] = directional_view(bounds, directional, config.map_size);
    block.views[gpu::SHADOW_VIEW_SPOT] =
        spot_view(bounds, spot_position, spot_direction, spot_outer_deg, config.map_size);
    block.pcf = glm::vec4(config.filter_radius, config.normal_offset, 1.0f / float(config.map_size), 0.0f);
    for (uint32_t i = 0; i < point_count; ++i) {
        // The far distance reaches the far side of the casters' bounding sphere (with 1% to spare).
        const glm::vec3 position(points.lights[i].position);
        const float far_plane = 1.01f * (glm::length(bounds.center() - position) + std::max(bounds.radius(), 1e-6f));
        block.points[i] = glm::vec4(position, 1.0f / far_plane);
    }
    block.point_map =
        glm::vec4(1.0f / float(point_face_size(config, point_count)), shadow_slope_bias(config), 0.0f, 0.0f);
    return block;
}

} // namespace scene
