#include "scene/morph_targets.h"

#include <algorithm>

#include "scene/model.h"

namespace scene {
namespace {

constexpr float MIN_LENGTH_SQ = 1e-12f;

glm::vec3 renormalised(glm::vec3 blended, glm::vec3 base) {
    float length_sq = glm::dot(blended, blended);
    return length_sq > MIN_LENGTH_SQ ? blended / std::sqrt(length_sq) : base;
}

} // namespace

void blend_morph(const MorphTargets& targets, const Vertex* base, std::span<const float> weights, Vertex* out) {
    const size_t n = targets.vertex_count;
    const bool directions = !targets.normals.empty() || !targets.tangents.empty();
    // Vertex by vertex, each written once: `out` may be write-combined mapped memory, which must
    // not be read back.
    for (size_t v = 0; v < n; ++v) {
        Vertex blended = base[v];
        glm::vec3 tangent(blended.tangent);
        for (size_t t = 0; t < targets.target_count; ++t) {
            const float w = weights[t];
            if (w == 0.0f)
                continue;
            const size_t at = t * n + v;
            if (!targets.positions.empty())
                blended.position += w * targets.positions[at];
            if (!targets.normals.empty())
                blended.normal += w * targets.normals[at];
            if (!targets.tangents.empty())
                tangent += w * targets.tangents[at];
        }
        if (directions) {
            blended.normal = renormalised(blended.normal, base[v].normal);
            blended.tangent = glm::vec4(renormalised(tangent, glm::vec3(base[v].tangent)), base[v].tangent.w);
        }
        out[v] = blended;
    }
}

void compute_delta_extent(MorphTargets& targets) {
    const size_t n = targets.vertex_count;
    targets.delta_min.assign(targets.target_count, glm::vec3(0.0f));
    targets.delta_max.assign(targets.target_count, glm::vec3(0.0f));
    if (targets.positions.empty())
        return;
    for (size_t t = 0; t < targets.target_count; ++t) {
        for (size_t v = 0; v < n; ++v) {
            targets.delta_min[t] = glm::min(targets.delta_min[t], targets.positions[t * n + v]);
            targets.delta_max[t] = glm::max(targets.delta_max[t], targets.positions[t * n + v]);
        }
    }
}

Bounds morphed_bounds(const Bounds& box, const MorphTargets& targets, std::span<const float> weights) {
    Bounds out = box;
    for (size_t t = 0; t < targets.target_count && !targets.delta_min.empty(); ++t) {
        const glm::vec3 a = weights[t] * targets.delta_min[t];
        const glm::vec3 b = weights[t] * targets.delta_max[t];
        out.min += glm::min(a, b);
        out.max += glm::max(a, b);
    }
    return out;
}

} // namespace scene
