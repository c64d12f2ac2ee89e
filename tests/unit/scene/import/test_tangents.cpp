// Generated tangents: unit, orthogonal to N, glTF handedness, and close to analytic / supplied ones.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "scene/import/gltf/loader.h"
#include "scene/import/tangents.h"

namespace {

using scene::Vertex;

constexpr float PI = 3.14159265358979f;

Vertex vertex(glm::vec3 p, glm::vec3 n, glm::vec2 uv) {
    Vertex v;
    v.position = p;
    v.normal = n;
    v.uv0 = uv;
    return v;
}

glm::vec3 bitangent(const Vertex& v) {
    return glm::cross(v.normal, glm::vec3(v.tangent)) * v.tangent.w;
}

void expect_orthonormal(const std::vector<Vertex>& vertices) {
    for (const Vertex& v : vertices) {
        glm::vec3 t(v.tangent);
        EXPECT_FALSE(std::isnan(t.x) || std::isnan(t.y) || std::isnan(t.z));
        EXPECT_NEAR(glm::length(t), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(t, v.normal), 0.0f, 1e-5f);
        EXPECT_TRUE(v.tangent.w == 1.0f || v.tangent.w == -1.0f);
    }
}

float angle_deg(glm::vec3 a, glm::vec3 b) {
    return glm::degrees(std::acos(glm::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f)));
}

// Quad in the XY plane facing +Z; glTF layout: u grows along +X, v grows along -Y (image-down).
std::vector<Vertex> plane(bool mirror_u) {
    glm::vec3 n(0, 0, 1);
    auto u = [&](float x) { return mirror_u ? 1.0f - x : x; };
    return {vertex({0, 0, 0}, n, {u(0), 1}), vertex({1, 0, 0}, n, {u(1), 1}), vertex({1, 1, 0}, n, {u(1), 0}),
            vertex({0, 1, 0}, n, {u(0), 0})};
}

TEST(Tangents, PlaneFollowsGltfConvention) {
    std::vector<Vertex> v = plane(false);
    std::vector<uint32_t> idx{0, 1, 2, 0, 2, 3};
    scene::import::generate_tangents(v, idx, 0);
    ASSERT_EQ(v.size(), 4u);
    expect_orthonormal(v);
    for (const Vertex& x : v) {
        EXPECT_NEAR(x.tangent.x, 1.0f, 1e-6f);
        EXPECT_EQ(x.tangent.w, 1.0f);
        EXPECT_NEAR(bitangent(x).y, 1.0f, 1e-6f); // image-up = decreasing V = +Y
    }
}

TEST(Tangents, MirroredPlaneIsLeftHanded) {
    std::vector<Vertex> v = plane(true);
    std::vector<uint32_t> idx{0, 1, 2, 0, 2, 3};
    scene::import::generate_tangents(v, idx, 0);
    expect_orthonormal(v);
    for (const Vertex& x : v) {
        EXPECT_NEAR(x.tangent.x, -1.0f, 1e-6f);
        EXPECT_EQ(x.tangent.w, -1.0f);
        EXPECT_NEAR(bitangent(x).y, 1.0f, 1e-6f);
    }
}

// The handedness worked out by hand for each way a square's UVs can sit on it, facing +Z and
// facing -Z. B = cross(N, T) * w must point toward image-up (decreasing v), so w is +1 where
// cross(N, T) already points that way and -1 where it points the other way:
//
//   N    u grows along  v grows along  T    cross(N, T)  image-up  w
//   +Z   +X             -Y             +X   +Y           +Y        +1  (glTF's usual layout)
//   +Z   -X             -Y             -X   -Y           +Y        -1  (u mirrored)
//   +Z   +X             +Y             +X   +Y           -Y        -1  (v mirrored)
//   +Z   -X             +Y             -X   -Y           -Y        +1  (turned by 180 degrees)
//   -Z   each of the above: cross(N, T) turns round, so w is the opposite of the +Z row
//
// A generator whose every w is negated fails every row; one that reads w from the UV layout alone
// (ignoring N) fails the -Z rows.
TEST(Tangents, HandednessOfEachUvLayoutByHand) {
    struct Layout {
        float u_along_x; // +1: u grows toward +X, -1: toward -X
        float v_along_y; // -1: v grows toward -Y (image-up is +Y), +1: toward +Y
        float normal_z;
        float w;
    };
    const Layout layouts[] = {{+1, -1, +1, +1}, {-1, -1, +1, -1}, {+1, +1, +1, -1}, {-1, +1, +1, +1},
                              {+1, -1, -1, -1}, {-1, -1, -1, +1}, {+1, +1, -1, +1}, {-1, +1, -1, -1}};
    for (const Layout& layout : layouts) {
        const glm::vec3 n(0, 0, layout.normal_z);
        // The unit square's corners; (u, v) in [0, 1]^2 laid out as the row says.
        std::vector<Vertex> v;
        for (glm::vec2 corner : {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(1, 1), glm::vec2(0, 1)}) {
            const float u = layout.u_along_x > 0 ? corner.x : 1.0f - corner.x;
            const float vv = layout.v_along_y > 0 ? corner.y : 1.0f - corner.y;
            v.push_back(vertex({corner.x, corner.y, 0}, n, {u, vv}));
        }
        // Counter-clockwise seen from the side N points to.
        std::vector<uint32_t> idx = layout.normal_z > 0 ? std::vector<uint32_t>{0, 1, 2, 0, 2, 3}
                                                        : std::vector<uint32_t>{0, 2, 1, 0, 3, 2};
        scene::import::generate_tangents(v, idx, 0);
        ASSERT_EQ(v.size(), 4u);
        expect_orthonormal(v);
        const glm::vec3 image_up(0, -layout.v_along_y, 0);
        for (const Vertex& x : v) {
            SCOPED_TRACE(testing::Message() << "u along " << layout.u_along_x << "X, v along " << layout.v_along_y
                                            << "Y, N = " << layout.normal_z << "Z");
            EXPECT_EQ(x.tangent.w, layout.w);
            EXPECT_NEAR(x.tangent.x, layout.u_along_x, 1e-6f);
            EXPECT_LT(angle_deg(bitangent(x), image_up), 1e-3f);
        }
    }
}

TEST(Tangents, SharedEdgeWithMirroredUvsIsSplit) {
    // Two quads sharing the edge x = 1; the right one mirrors U (as in the corpus case).
    glm::vec3 n(0, 0, 1);
    std::vector<Vertex> v{vertex({0, 0, 0}, n, {0, 1}), vertex({1, 0, 0}, n, {1, 1}),
                          vertex({1, 1, 0}, n, {1, 0}), vertex({0, 1, 0}, n, {0, 0}),
                          vertex({2, 0, 0}, n, {0, 1}), vertex({2, 1, 0}, n, {0, 0})};
    std::vector<uint32_t> idx{0, 1, 2, 0, 2, 3, 1, 4, 5, 1, 5, 2};
    scene::import::generate_tangents(v, idx, 0);
    EXPECT_EQ(v.size(), 8u); // the two shared vertices got a twin
    expect_orthonormal(v);
    for (size_t t = 0; t < idx.size(); t += 3) {
        float w = t < 6 ? 1.0f : -1.0f;
        for (size_t k = 0; k < 3; ++k) {
            EXPECT_EQ(v[idx[t + k]].tangent.w, w) << "triangle " << t / 3;
            EXPECT_NEAR(v[idx[t + k]].tangent.x, w, 1e-5f);
        }
    }
}

TEST(Tangents, CubeMatchesAnalytic) {
    // Each face: origin corner o, edge a along +u, edge b along +v (image-down).
    struct Face {
        glm::vec3 o, a, b;
    };
    std::vector<Face> faces{{{-1, 1, 1}, {2, 0, 0}, {0, -2, 0}}, {{1, 1, -1}, {-2, 0, 0}, {0, -2, 0}},
                            {{1, 1, 1}, {0, 0, -2}, {0, -2, 0}}, {{-1, 1, -1}, {0, 0, 2}, {0, -2, 0}},
                            {{-1, 1, -1}, {2, 0, 0}, {0, 0, 2}}, {{-1, -1, 1}, {2, 0, 0}, {0, 0, -2}}};
    std::vector<Vertex> v;
    std::vector<uint32_t> idx;
    for (const Face& f : faces) {
        glm::vec3 n = glm::normalize(glm::cross(f.a, -f.b)); // outward for these faces
        uint32_t base = uint32_t(v.size());
        v.push_back(vertex(f.o, n, {0, 0}));
        v.push_back(vertex(f.o + f.a, n, {1, 0}));
        v.push_back(vertex(f.o + f.a + f.b, n, {1, 1}));
        v.push_back(vertex(f.o + f.b, n, {0, 1}));
        idx.insert(idx.end(), {base, base + 3, base + 2, base, base + 2, base + 1});
    }
    scene::import::generate_tangents(v, idx, 0);
    ASSERT_EQ(v.size(), 24u);
    expect_orthonormal(v);
    for (size_t i = 0; i < v.size(); ++i) {
        const Face& f = faces[i / 4];
        EXPECT_LT(angle_deg(glm::vec3(v[i].tangent), f.a), 1e-3f) << "vertex " << i;
        EXPECT_LT(angle_deg(bitangent(v[i]), -f.b), 1e-3f) << "vertex " << i;
    }
}

TEST(Tangents, UvSphereMatchesAnalytic) {
    const int rings = 32;
    const int segments = 64;
    std::vector<Vertex> v;
    for (int r = 0; r <= rings; ++r) {
        for (int s = 0; s <= segments; ++s) {
            float theta = PI * float(r) / rings;         // from the north pole: v grows downward
            float phi = 2.0f * PI * float(s) / segments; // u grows with phi
            glm::vec3 p(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
            v.push_back(vertex(p, p, {float(s) / segments, float(r) / rings}));
        }
    }
    std::vector<uint32_t> idx;
    for (int r = 0; r < rings; ++r) {
        for (int s = 0; s < segments; ++s) {
            uint32_t a = uint32_t(r * (segments + 1) + s);
            uint32_t b = a + uint32_t(segments + 1);
            idx.insert(idx.end(), {a, b, b + 1, a, b + 1, a + 1});
        }
    }
    scene::import::generate_tangents(v, idx, 0);
    expect_orthonormal(v);
    float worst = 0.0f;
    for (int r = 2; r <= rings - 2; ++r) {   // the poles have no defined dP/du
        for (int s = 1; s < segments; ++s) { // seam vertices see triangles on one side only
            const Vertex& x = v[size_t(r * (segments + 1) + s)];
            float phi = 2.0f * PI * float(s) / segments;
            glm::vec3 analytic(std::cos(phi), 0.0f, -std::sin(phi)); // d/dphi of the position
            worst = std::max(worst, angle_deg(glm::vec3(x.tangent), analytic));
            EXPECT_EQ(x.tangent.w, 1.0f);
        }
    }
    EXPECT_LT(worst, 1.0f);
}

TEST(Tangents, DegenerateUvsGivePerpendicularUnitVectors) {
    glm::vec3 n = glm::normalize(glm::vec3(0.3f, -0.5f, 0.8f));
    std::vector<Vertex> v{vertex({0, 0, 0}, n, {0.5f, 0.5f}), vertex({1, 0, 0}, n, {0.5f, 0.5f}),
                          vertex({0, 1, 0}, n, {0.5f, 0.5f})};
    std::vector<uint32_t> idx{0, 1, 2};
    scene::import::generate_tangents(v, idx, 0);
    expect_orthonormal(v);
}

#ifdef VKPHONG_CORPUS_DIR
// Generated vs supplied tangents on the corpus models that ship TANGENT. AnimatedMorphCube's
// UVs are all zero (no UV gradient), so only primitives with a UV extent take part.
TEST(Tangents, AgreeWithSuppliedOnCorpusModels) {
    std::vector<float> errors;
    size_t same_w = 0;
    for (const char* path :
         {"valid/tinygltf_Cube/Cube.gltf", "valid/assimp_AnimatedMorphCube/AnimatedMorphCube.gltf"}) {
        scene::Model m =
            scene::load_gltf(std::string(VKPHONG_CORPUS_DIR "/") + path, scene::LoadOptions{});
        for (const scene::Primitive& prim : m.primitives) {
            ASSERT_TRUE(prim.tangents_from_file) << path;
            auto first = m.vertices.begin() + prim.vertex_offset;
            std::vector<Vertex> supplied(first, first + prim.vertex_count);
            glm::vec2 lo = supplied[0].uv0;
            glm::vec2 hi = supplied[0].uv0;
            for (const Vertex& v : supplied) {
                lo = glm::min(lo, v.uv0);
                hi = glm::max(hi, v.uv0);
            }
            if (hi.x <= lo.x || hi.y <= lo.y) {
                continue;
            }
            std::vector<uint32_t> idx(m.indices.begin() + prim.first_index,
                                      m.indices.begin() + prim.first_index + prim.index_count);
            std::vector<Vertex> generated = supplied;
            scene::import::generate_tangents(generated, idx, 0);
            for (size_t i = 0; i < supplied.size(); ++i) {
                errors.push_back(angle_deg(glm::vec3(generated[i].tangent), glm::vec3(supplied[i].tangent)));
                same_w += generated[i].tangent.w == supplied[i].tangent.w ? 1 : 0;
            }
        }
    }
    ASSERT_FALSE(errors.empty());
    std::sort(errors.begin(), errors.end());
    float median = errors[errors.size() / 2];
    float p95 = errors[std::min(errors.size() - 1, errors.size() * 95 / 100)];
    float max = errors.back();
    std::cout << "  tangent.xyz angle error over " << errors.size() << " vertices (deg): median " << median
              << ", p95 " << p95 << ", max " << max << "; same w: " << same_w << "\n";
    EXPECT_LT(median, 1.0f);
    EXPECT_LT(p95, 5.0f);
    // Cube.gltf's w follows bitangent = +dP/dv, the opposite of glTF's image-up convention, on
    // every face. By hand for its +Y face (vertices 3, 4, 5): N = +Y; from (-1,1,-1) at uv (0,0) to
    // (1,1,-1) at uv (1,0) u grows along +X, so T = +X; from there to (1,1,1) at uv (1,-1) v falls
    // along +Z, so image-up is +Z. cross(N, T) = -Z, hence w = -1 by the glTF rule, and the file
    // says +1. So no generated w may equal the file's: a generator that negated every w would
    // agree with all of them.
    EXPECT_EQ(same_w, 0u);
}
#endif

} // namespace

// A tangent parallel to the normal (the default (1,0,0) on a +X face) would make the shader's
// Gram-Schmidt divide by zero; it is replaced by a perpendicular one, keeping the handedness.
TEST(Tangents, ParallelTangentsAreMadeUsable) {
    std::vector<scene::Vertex> vertices(2);
    vertices[0].normal = {1, 0, 0};
    vertices[0].tangent = {1, 0, 0, -1};
    vertices[1].normal = {0, 0, 1};
    vertices[1].tangent = {1, 0, 0, 1};
    scene::import::make_tangents_usable(vertices);
    EXPECT_NEAR(glm::dot(glm::vec3(vertices[0].tangent), vertices[0].normal), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(glm::vec3(vertices[0].tangent)), 1.0f, 1e-6f);
    EXPECT_EQ(vertices[0].tangent.w, -1.0f);
    EXPECT_EQ(vertices[1].tangent, glm::vec4(1, 0, 0, 1)); // already fine: untouched
}
