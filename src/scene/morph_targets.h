// Morph targets (the glTF 2.0 spec's "Morph Targets"): one primitive's per-target vertex deltas
// and their blend with a node's weights. Pure CPU: the renderer blends into a per-frame vertex
// buffer with blend_morph() (docs/morph-targets.md says why not on the GPU).
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace scene {

struct Vertex;
struct Bounds;

struct MorphTargets {
    uint32_t target_count = 0;
    uint32_t vertex_count = 0;
    // Target t's delta of vertex v at [t * vertex_count + v]; an attribute no target moves is
    // empty. TANGENT deltas are xyz: the handedness w never changes.
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec3> tangents;
    // Per target, the least and greatest POSITION delta over the vertices (zero when it has none),
    // for framing: the morphed extent for any weights lies inside the box they span.
    std::vector<glm::vec3> delta_min;
    std::vector<glm::vec3> delta_max;
};

// base + sum over targets of weight * delta, for vertex_count vertices written to `out`; normals
// and tangents are renormalised (a blend of length zero keeps the base direction). Targets with
// weight 0 are skipped.
void blend_morph(const MorphTargets& targets, const Vertex* base, std::span<const float> weights, Vertex* out);

// Fills delta_min / delta_max from positions.
void compute_delta_extent(MorphTargets& targets);

// `box` (an object-space primitive bound at rest) grown by what the weights can add: per target,
// weight times the delta extent, on the side the weight's sign picks. Exact for one target; a
// conservative bound for several.
Bounds morphed_bounds(const Bounds& box, const MorphTargets& targets, std::span<const float> weights);

} // namespace scene
