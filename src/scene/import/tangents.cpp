#include "scene/import/tangents.h"

#include <cmath>

namespace scene::import {

namespace {

constexpr float DEGENERATE_UV_AREA = 1e-12f; // |du1*dv2 - du2*dv1| below this: no usable UV gradient
constexpr float TINY_LENGTH_SQ = 1e-20f;

struct TriangleFrame {
    glm::vec3 tangent{0.0f}; // unit dP/du, or zero when the UVs are degenerate
    int sign = 0;            // handedness +1 / -1, 0 when degenerate
};

// dP/du and dP/dv from the triangle's edges and UV deltas (solve [e1 e2] = [dP/du dP/dv] * duv).
TriangleFrame triangle_frame(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec2 t0, glm::vec2 t1,
                             glm::vec2 t2) {
    glm::vec3 e1 = p1 - p0;
    glm::vec3 e2 = p2 - p0;
    glm::vec2 d1 = t1 - t0;
    glm::vec2 d2 = t2 - t0;
    float det = d1.x * d2.y - d2.x * d1.y;
    TriangleFrame frame;
    if (!(std::abs(det) > DEGENERATE_UV_AREA)) {
        return frame;
    }
    glm::vec3 dp_du = (e1 * d2.y - e2 * d1.y) / det;
    glm::vec3 dp_dv = (e2 * d1.x - e1 * d2.x) / det;
    if (glm::dot(dp_du, dp_du) < TINY_LENGTH_SQ) {
        return frame;
    }
    frame.tangent = glm::normalize(dp_du);
    // Image-up is -dP/dv (V grows downward in glTF). Right-handed when cross(N, T) agrees with it.
    glm::vec3 face_normal = glm::cross(e1, e2);
    frame.sign = glm::dot(glm::cross(face_normal, dp_du), -dp_dv) >= 0.0f ? 1 : -1;
    return frame;
}

// Angle of the triangle at corner a; MikkTSpace weights each face's contribution by it.
float corner_angle(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    glm::vec3 u = b - a;
    glm::vec3 v = c - a;
    float lu = glm::length(u);
    float lv = glm::length(v);
    if (lu == 0.0f || lv == 0.0f) {
        return 0.0f;
    }
    return std::acos(glm::clamp(glm::dot(u, v) / (lu * lv), -1.0f, 1.0f));
}

glm::vec2 transformed_uv(const Vertex& v, uint32_t uv_set, glm::vec3 row0, glm::vec3 row1) {
    glm::vec3 uv1(uv_set == 0 ? v.uv0 : v.uv1, 1.0f);
    return {glm::dot(row0, uv1), glm::dot(row1, uv1)};
}

} // namespace

glm::vec3 any_perpendicular(glm::vec3 n) {
    // Cross with the axis least aligned with n: never near-parallel, so never zero.
    glm::vec3 axis = std::abs(n.x) < 0.57f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(glm::cross(axis, n));
}

void make_tangents_usable(std::vector<Vertex>& vertices) {
    for (Vertex& v : vertices) {
        glm::vec3 t(v.tangent);
        glm::vec3 along_surface = t - glm::dot(t, v.normal) * v.normal;
        if (glm::dot(along_surface, along_surface) < 1e-6f)
            v.tangent = glm::vec4(any_perpendicular(v.normal), v.tangent.w);
    }
}

void generate_tangents(std::vector<Vertex>& vertices, std::vector<uint32_t>& indices, uint32_t uv_set,
                       glm::vec3 uv_row0, glm::vec3 uv_row1) {
    size_t triangle_count = indices.size() / 3;
    std::vector<TriangleFrame> frames(triangle_count);
    // Per original vertex: how many non-degenerate triangles of each handedness use it.
    std::vector<uint32_t> positive(vertices.size(), 0);
    std::vector<uint32_t> negative(vertices.size(), 0);
    for (size_t t = 0; t < triangle_count; ++t) {
        const Vertex& a = vertices[indices[3 * t]];
        const Vertex& b = vertices[indices[3 * t + 1]];
        const Vertex& c = vertices[indices[3 * t + 2]];
        frames[t] = triangle_frame(
            a.position, b.position, c.position, transformed_uv(a, uv_set, uv_row0, uv_row1),
            transformed_uv(b, uv_set, uv_row0, uv_row1), transformed_uv(c, uv_set, uv_row0, uv_row1));
        for (int k = 0; k < 3; ++k) {
            uint32_t v = indices[3 * t + size_t(k)];
            (frames[t].sign < 0 ? negative[v] : positive[v]) += frames[t].sign != 0 ? 1 : 0;
        }
    }
    // Each vertex keeps its majority handedness; corners of the other handedness move to a copy.
    size_t original_count = vertices.size();
    std::vector<int> primary(original_count);
    std::vector<uint32_t> twin(original_count, UINT32_MAX);
    for (size_t v = 0; v < original_count; ++v) {
        primary[v] = negative[v] > positive[v] ? -1 : 1;
    }
    std::vector<glm::vec3> sum(original_count, glm::vec3(0.0f));
    for (size_t t = 0; t < triangle_count; ++t) {
        for (int k = 0; k < 3; ++k) {
            uint32_t& index = indices[3 * t + size_t(k)];
            uint32_t v = index;
            if (frames[t].sign != 0 && frames[t].sign != primary[v]) {
                if (twin[v] == UINT32_MAX) {
                    twin[v] = uint32_t(vertices.size());
                    vertices.push_back(vertices[v]);
                    sum.push_back(glm::vec3(0.0f));
                }
                index = twin[v];
            }
            const glm::vec3& p0 = vertices[indices[3 * t + size_t(k)]].position;
            const glm::vec3& p1 = vertices[indices[3 * t + size_t((k + 1) % 3)]].position;
            const glm::vec3& p2 = vertices[indices[3 * t + size_t((k + 2) % 3)]].position;
            sum[index] += frames[t].tangent * corner_angle(p0, p1, p2);
        }
    }
    for (size_t v = 0; v < vertices.size(); ++v) {
        Vertex& vertex = vertices[v];
        glm::vec3 n = vertex.normal;
        // Gram-Schmidt: remove the normal's part so T is in the tangent plane of the shading normal.
        glm::vec3 t = sum[v] - n * glm::dot(n, sum[v]);
        t = glm::dot(t, t) > TINY_LENGTH_SQ ? glm::normalize(t) : any_perpendicular(n);
        vertex.tangent = glm::vec4(t, 1.0f);
    }
    for (size_t v = 0; v < original_count; ++v) {
        vertices[v].tangent.w = float(primary[v]);
        if (twin[v] != UINT32_MAX) {
            vertices[twin[v]].tangent.w = float(-primary[v]);
        }
    }
}

} // namespace scene::import
