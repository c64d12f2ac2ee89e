// Shadow settings (the scene file's "shadows" block, --shadows) and the shadow views they give at
// one frame: the directional light's orthographic map fitted to the scene's bounds, the spot
// light's perspective map over its outer cone and the point lights' cube maps of distance
// (docs/lighting.md, Shadows).
#pragma once
#include <cstdint>
#include <optional>

#include <glm/glm.hpp>

#include "interface.h"
#include "scene/model.h"

namespace scene {

struct ShadowConfig {
    bool directional = true; // the directional light casts shadows
    bool spot = true;        // the spot light casts shadows
    uint32_t map_size = 2048; // texels per side of each map
    float filter_radius = 1.0f; // PCF: texels between the 2x2 taps (each a bilinear 2x2): 1 covers 3x3 texels
    float bias = 1.0f;          // slope-scaled depth bias in texels, beyond the filter's own reach
    float normal_offset = 1.0f; // the receiver moves this many texels along its normal
    bool point = true;              // the lit point lights cast shadows (a cube map each)
    uint32_t point_map_size = 512;  // texels per side of a cube face, for up to 4 casting lights
};

inline constexpr uint32_t MIN_SHADOW_MAP_SIZE = 16;
inline constexpr uint32_t MAX_SHADOW_MAP_SIZE = 8192;
inline constexpr float MAX_SHADOW_FILTER_RADIUS = 8.0f;
inline constexpr uint32_t MAX_POINT_SHADOW_MAP_SIZE = 1024; // 4 lights: 4 x 6 x 1024^2 x 4 bytes, 96 MiB

// The face size of `casting` point lights' cube maps: point_map_size for up to 4 lights, halved
// for 5 to 8 and quartered for 9 to 16 (never below MIN_SHADOW_MAP_SIZE), so the maps never take
// more memory or fill time than four lights' at the configured size.
uint32_t point_face_size(const ShadowConfig& config, uint32_t casting);

// The slope factor of the depth pass's hardware bias: the farthest PCF tap must still find a lit
// surface in front of itself. 1.5 filter radii plus the bilinear footprint was the diagonal reach
// of the former 3x3 taps; it is more than the 2x2 taps' (half a radius per axis) and was kept, as
// the shadow tests (acne, contact) were measured with it.
float shadow_slope_bias(const ShadowConfig& config);

// Whether a sphere at `offset` from a point light, `radius` in size, reaches into cube face
// `face`'s 90-degree frustum (faces in Vulkan's order +X, -X, +Y, -Y, +Z, -Z): no farther than
// its radius outside any of the four side planes, which pass through the light at 45 degrees to
// the face's axis. Conservative: a sphere near a frustum's corner may pass without touching it.
bool sphere_reaches_cube_face(const glm::vec3& offset, float radius, uint32_t face);

// The shadow views of one frame. `bounds` are the casters' world bounds; `directional` is the
// light's travel direction (unit) and `spot_*` the spot light's placement and outer cone;
// lights [0, point_count) of `points` get cube maps reaching past the farthest caster.
gpu::ShadowBlock shadow_block(const ShadowConfig& config, const Bounds& bounds, const glm::vec3& directional,
                              const glm::vec3& spot_position, const glm::vec3& spot_direction,
                              float spot_outer_deg, const gpu::PointLightsBlock& points, uint32_t point_count);

} // namespace scene
