// Shadow settings (the scene file's "shadows" block, --shadows) and the shadow views they give at
// one frame: the directional light's orthographic map fitted to the scene's bounds and the spot
// light's perspective map over its outer cone (docs/lighting.md, Shadows).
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
    float filter_radius = 1.0f; // PCF: texels between the 3x3 taps (each tap a bilinear 2x2)
    float bias = 1.0f;          // slope-scaled depth bias in texels, beyond the filter's own reach
    float normal_offset = 1.0f; // the receiver moves this many texels along its normal
};

inline constexpr uint32_t MIN_SHADOW_MAP_SIZE = 16;
inline constexpr uint32_t MAX_SHADOW_MAP_SIZE = 8192;
inline constexpr float MAX_SHADOW_FILTER_RADIUS = 8.0f;

// The slope factor of the depth pass's hardware bias: the farthest PCF tap (1.5 filter radii,
// diagonal, plus the bilinear footprint) must still find a lit surface in front of itself.
float shadow_slope_bias(const ShadowConfig& config);

// The shadow views of one frame. `bounds` are the casters' world bounds; `directional` is the
// light's travel direction (unit) and `spot_*` the spot light's placement and outer cone.
gpu::ShadowBlock shadow_block(const ShadowConfig& config, const Bounds& bounds, const glm::vec3& directional,
                              const glm::vec3& spot_position, const glm::vec3& spot_direction,
                              float spot_outer_deg);

} // namespace scene
