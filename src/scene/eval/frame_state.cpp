// Camera and lights at time t, packed into the uniform blocks of shaders_glsl/interface.h.
#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/eval/frame_state.h"

namespace scene {
namespace {

// Where an orbit is at time t (docs/scene-file.md): (sin(speed t) radius, height, cos(speed t) radius)
// from its centre, so at t = 0 it sits on the centre's +Z side.
glm::vec3 orbit_position(const Orbit& orbit, const glm::vec3& center, float seconds) {
    const float angle = orbit.speed * seconds;
    return center + glm::vec3(std::sin(angle) * orbit.radius, orbit.height, std::cos(angle) * orbit.radius);
}

// Normalizes any non-zero float vector: dividing by the largest component first keeps the squared
// length from overflowing or underflowing (a direction of [1e30, 0, 0] is still +X).
glm::vec3 unit(const glm::vec3& v) {
    const float largest = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    return glm::normalize(v / largest);
}

glm::vec4 colour(const glm::vec3& c) {
    return glm::vec4(c, 0.0f);
}

glm::vec4 attenuation(const Attenuation& a) {
    return {a.constant, a.linear, a.quadratic, 0.0f};
}

gpu::CameraBlock camera_block(const CameraConfig& camera, const glm::vec3& position, float aspect) {
    const glm::vec3 forward = unit(camera.target - position);
    // lookAt needs an up that is not along the view: looking straight down (or up), use the up a
    // camera tilted from looking along -Z would have, -Z (or +Z).
    const bool up_usable = glm::length(glm::cross(forward, camera.up)) > 1e-4f * glm::length(camera.up);
    const glm::vec3 up = up_usable ? camera.up : glm::vec3(0.0f, 0.0f, forward.y < 0.0f ? -1.0f : 1.0f);

    gpu::CameraBlock block{};
    block.view = glm::lookAt(position, camera.target, up);
    block.projection =
        glm::perspective(glm::radians(camera.fov_deg), aspect, camera.near_plane, camera.far_plane);
    block.projection[1][1] *= -1.0f; // Vulkan's clip-space y points down; keep world +Y up on screen
    block.position = glm::vec4(position, 1.0f);
    return block;
}

gpu::DirectionalBlock directional_block(const std::optional<DirectionalConfig>& light) {
    gpu::DirectionalBlock block{};
    if (light) {
        block.direction = glm::vec4(unit(light->direction), 0.0f);
        block.ambient = colour(light->ambient);
        block.diffuse = colour(light->diffuse);
        block.specular = colour(light->specular);
    }
    return block;
}

gpu::PointLightsBlock points_block(const std::vector<PointConfig>& points, float seconds) {
    gpu::PointLightsBlock block{};
    const size_t count = std::min<size_t>(points.size(), gpu::MAX_POINT_LIGHTS);
    for (size_t i = 0; i < count; ++i) {
        const PointConfig& point = points[i];
        const glm::vec3 position =
            point.orbit ? orbit_position(*point.orbit, point.orbit_center, seconds) : point.position;
        block.lights[i] = {glm::vec4(position, 1.0f), colour(point.ambient), colour(point.diffuse),
                           colour(point.specular), attenuation(point.attenuation)};
    }
    return block;
}

gpu::SpotBlock spot_block(const std::optional<SpotConfig>& spot, const glm::vec3& camera_position,
                          const glm::vec3& camera_target) {
    gpu::SpotBlock block{};
    if (!spot || !spot->on)
        return block;
    // The flashlight sits at the viewer and points where the viewer looks, every frame.
    const glm::vec3 position = spot->follow_camera ? camera_position : spot->position;
    const glm::vec3 direction = spot->follow_camera ? camera_target - camera_position : spot->direction;
    block.position = glm::vec4(position, 0.0f);
    block.direction = glm::vec4(unit(direction), 0.0f);
    block.ambient = colour(spot->ambient);
    block.diffuse = colour(spot->diffuse);
    block.specular = colour(spot->specular);
    block.attenuation = attenuation(spot->attenuation);
    block.cone = glm::vec4(std::cos(glm::radians(spot->cutoff_deg)),
                           std::cos(glm::radians(spot->outer_cutoff_deg)), 0.0f, 0.0f);
    return block;
}

} // namespace

FrameState evaluate_frame(const SceneConfig& config, float seconds, float aspect, DebugView debug) {
    const CameraConfig& camera = config.camera;
    const glm::vec3 position =
        camera.orbit ? orbit_position(*camera.orbit, camera.target, seconds) : camera.position;
    FrameState frame;
    frame.camera = camera_block(camera, position, aspect);
    frame.directional = directional_block(config.directional);
    frame.points = points_block(config.points, seconds);
    frame.spot = spot_block(config.spot, position, camera.target);
    frame.features.point_lights =
        static_cast<uint32_t>(std::min<size_t>(config.points.size(), gpu::MAX_POINT_LIGHTS));
    frame.features.directional = config.directional.has_value();
    frame.features.spot = config.spot && config.spot->on;
    frame.features.shading = config.shading;
    frame.features.environment = !config.environment.empty();
    frame.features.debug = debug;
    frame.background = config.background;
    frame.light_cube_size = config.light_cube_size;
    if (config.shadows) {
        const ShadowConfig& shadows = *config.shadows;
        // A flashlight held at the eye casts no shadow the eye can see: every point the camera
        // sees is the nearest surface along its ray from the eye, so from the light too, and its
        // visibility is 1 wherever the cone reaches. Its map would only add filter halos at
        // silhouettes, for a depth pass of the scene every time the camera moves.
        const bool spot_casts = frame.features.spot && shadows.spot && !config.spot->follow_camera;
        frame.features.shadows = (frame.features.directional && shadows.directional ? gpu::LIGHT_DIRECTIONAL : 0u) |
                                 (spot_casts ? gpu::LIGHT_SPOT : 0u) |
                                 (frame.features.point_lights > 0 && shadows.point ? gpu::LIGHT_POINT : 0u);
        const float outer = config.spot ? config.spot->outer_cutoff_deg : 0.0f;
        const uint32_t casting_points = shadows.point ? frame.features.point_lights : 0u;
        frame.shadow = shadow_block(shadows, config.caster_bounds, glm::vec3(frame.directional.direction),
                                    glm::vec3(frame.spot.position), glm::vec3(frame.spot.direction), outer,
                                    frame.points, casting_points);
        frame.shadow_config = shadows;
    }
    return frame;
}

} // namespace scene
