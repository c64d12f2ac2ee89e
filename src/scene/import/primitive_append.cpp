#include "scene/import/primitive_append.h"

#include <limits>

namespace scene::import {

uint32_t append_primitive(const Context& ctx, const std::string& path, Primitive prim,
                          const std::vector<Vertex>& vertices, const std::vector<uint32_t>& indices,
                          Model& out) {
    constexpr size_t max_vertices = size_t(std::numeric_limits<int32_t>::max());
    if (out.vertices.size() + vertices.size() > max_vertices ||
        out.indices.size() + indices.size() > std::numeric_limits<uint32_t>::max()) {
        ctx.fail(path, "the model has more vertices or indices than 32-bit draws can address");
    }
    prim.vertex_offset = int32_t(out.vertices.size());
    prim.vertex_count = uint32_t(vertices.size());
    prim.first_index = uint32_t(out.indices.size());
    prim.index_count = uint32_t(indices.size());
    if (!indices.empty()) {
        prim.bounds = {vertices[indices[0]].position, vertices[indices[0]].position};
        for (uint32_t index : indices) {
            prim.bounds.min = glm::min(prim.bounds.min, vertices[index].position);
            prim.bounds.max = glm::max(prim.bounds.max, vertices[index].position);
        }
    }
    out.vertices.insert(out.vertices.end(), vertices.begin(), vertices.end());
    out.indices.insert(out.indices.end(), indices.begin(), indices.end());
    out.primitives.push_back(std::move(prim));
    return uint32_t(out.primitives.size() - 1);
}

} // namespace scene::import
