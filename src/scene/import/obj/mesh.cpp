#include "scene/import/obj/mesh.h"
#include "scene/import/obj/material.h"

#include <map>
#include <optional>
#include <unordered_map>

#include "base/stopwatch.h"
#include "scene/import/primitive_append.h"
#include "scene/import/tangents.h"

namespace scene::obj {

namespace {

constexpr float MIN_LENGTH_SQ = 1e-12f;

// A triangle corner's vertex, as far as it can be shared with other corners.
struct CornerKey {
    int position;
    int texcoord;
    int normal;     // the file's normal, or -1 for a computed one
    uint32_t group; // smoothing group of a computed normal
    bool operator==(const CornerKey&) const = default;
};

struct CornerHash {
    size_t operator()(const CornerKey& k) const {
        uint64_t h = uint64_t(uint32_t(k.position)) * 0x9E3779B97F4A7C15ull;
        h ^= (uint64_t(uint32_t(k.texcoord)) + 0x632BE59BD9B4E019ull + (h << 6) + (h >> 2));
        h ^= (uint64_t(uint32_t(k.normal)) + 0x85EBCA77C2B2AE63ull + (h << 6) + (h >> 2));
        h ^= (uint64_t(k.group) + 0x27D4EB2F165667C5ull + (h << 6) + (h >> 2));
        return size_t(h);
    }
};

// The triangles of one shape that use one material.
struct Part {
    uint32_t material = 0;
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;
    std::unordered_map<CornerKey, uint32_t, CornerHash> shared;
};

class MeshBuilder {
public:
    MeshBuilder(const import::Context& ctx, const tinyobj::attrib_t& attrib, bool smoothing_statements,
                Model& out)
        : ctx_(ctx), attrib_(attrib), smoothing_statements_(smoothing_statements), out_(out) {}

    double tangents_ms = 0;

    // Sums the (area-weighted) face normals of every smoothing group at each position, over the
    // faces that need them: those with a corner the file gives no normal.
    void accumulate(const tinyobj::shape_t& shape) {
        check(shape);
        for (size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
            uint32_t group = group_of(shape, f);
            const tinyobj::index_t* tri = &shape.mesh.indices[3 * f];
            if (group == 0 || (tri[0].normal_index >= 0 && tri[1].normal_index >= 0 && tri[2].normal_index >= 0)) {
                continue;
            }
            glm::vec3 n = face_normal(tri);
            for (int k = 0; k < 3; ++k) {
                smooth_[smooth_key(tri[k].vertex_index, group)] += n;
            }
        }
    }

    void build(const tinyobj::shape_t& shape) {
        std::vector<Part> parts;
        std::map<uint32_t, size_t> part_of; // material -> parts index, in order of first use
        for (size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
            uint32_t material = material_index(shape.mesh.material_ids[f]);
            auto [it, added] = part_of.try_emplace(material, parts.size());
            if (added) {
                parts.emplace_back().material = material;
            }
            Part& part = parts[it->second];
            const tinyobj::index_t* tri = &shape.mesh.indices[3 * f];
            glm::vec3 flat = face_normal(tri);
            flat = glm::dot(flat, flat) > MIN_LENGTH_SQ ? glm::normalize(flat) : glm::vec3(0.0f, 0.0f, 1.0f);
            for (int k = 0; k < 3; ++k) {
                part.indices.push_back(corner(part, tri[k], group_of(shape, f), flat));
            }
        }
        for (Part& part : parts) {
            const Material& material = out_.materials[part.material];
            Primitive prim;
            prim.mesh_name = shape.name;
            prim.material = part.material;
            if (material.normal.valid()) {
                base::Stopwatch watch;
                import::generate_tangents(part.vertices, part.indices, material.normal.texcoord,
                                          material.normal.transform_row0, material.normal.transform_row1);
                tangents_ms += watch.ms();
                prim.tangents_generated = true;
            }
            import::make_tangents_usable(part.vertices);
            uint32_t index = import::append_primitive(ctx_, "object '" + shape.name + "'", std::move(prim),
                                                      part.vertices, part.indices, out_);
            out_.draws.push_back(Draw{index, glm::mat4(1.0f), false, 0});
        }
    }

private:
    // The scan already refused indices out of range; this guards the reads below should
    // tinyobjloader ever disagree with it.
    void check(const tinyobj::shape_t& shape) const {
        const tinyobj::mesh_t& mesh = shape.mesh;
        size_t faces = mesh.num_face_vertices.size();
        bool ok = mesh.indices.size() == 3 * faces && mesh.material_ids.size() == faces &&
                  mesh.smoothing_group_ids.size() == faces;
        for (size_t f = 0; ok && f < faces; ++f) {
            ok = mesh.num_face_vertices[f] == 3;
        }
        for (const tinyobj::index_t& i : mesh.indices) {
            ok = ok && i.vertex_index >= 0 && size_t(i.vertex_index) < attrib_.vertices.size() / 3 &&
                 i.texcoord_index < int(attrib_.texcoords.size() / 2) &&
                 i.normal_index < int(attrib_.normals.size() / 3);
        }
        if (!ok) {
            ctx_.fail("object '" + shape.name + "'", "tinyobjloader produced faces that do not match the file");
        }
    }

    uint32_t group_of(const tinyobj::shape_t& shape, size_t face) const {
        return smoothing_statements_ ? shape.mesh.smoothing_group_ids[face] : 1u;
    }

    static uint64_t smooth_key(int position, uint32_t group) { return uint64_t(group) << 32 | uint32_t(position); }

    glm::vec3 position(int v) const {
        const tinyobj::real_t* p = &attrib_.vertices[3 * size_t(v)];
        return {float(p[0]), float(p[1]), float(p[2])};
    }

    // Twice the triangle's area, along its counter-clockwise normal.
    glm::vec3 face_normal(const tinyobj::index_t* tri) const {
        glm::vec3 p0 = position(tri[0].vertex_index);
        return glm::cross(position(tri[1].vertex_index) - p0, position(tri[2].vertex_index) - p0);
    }

    uint32_t corner(Part& part, const tinyobj::index_t& index, uint32_t group, glm::vec3 flat) {
        std::optional<glm::vec3> normal;
        if (index.normal_index >= 0) {
            const tinyobj::real_t* n = &attrib_.normals[3 * size_t(index.normal_index)];
            glm::vec3 given{float(n[0]), float(n[1]), float(n[2])};
            if (glm::dot(given, given) > MIN_LENGTH_SQ) {
                normal = glm::normalize(given);
            }
        }
        // A computed flat normal belongs to its face alone; every other vertex may be shared.
        bool shareable = normal.has_value() || group != 0;
        CornerKey key{index.vertex_index, index.texcoord_index, normal ? index.normal_index : -1,
                      normal ? 0u : group};
        if (shareable) {
            if (auto it = part.shared.find(key); it != part.shared.end()) {
                return it->second;
            }
        }
        if (!normal && group != 0) {
            glm::vec3 sum = smooth_[smooth_key(index.vertex_index, group)];
            normal = glm::dot(sum, sum) > MIN_LENGTH_SQ ? glm::normalize(sum) : flat;
        }
        Vertex v;
        v.position = position(index.vertex_index);
        v.normal = normal.value_or(flat);
        if (index.texcoord_index >= 0) {
            const tinyobj::real_t* t = &attrib_.texcoords[2 * size_t(index.texcoord_index)];
            // OBJ's v runs up from the image's bottom row; the model's (glTF's) runs down from the top.
            v.uv0 = {float(t[0]), 1.0f - float(t[1])};
        }
        uint32_t id = uint32_t(part.vertices.size());
        part.vertices.push_back(v);
        if (shareable) {
            part.shared.emplace(key, id);
        }
        return id;
    }

    uint32_t material_index(int obj_material) {
        // tinyobjloader gives -1 to faces before any usemtl and after one naming no known material.
        if (obj_material >= 0 && size_t(obj_material) < material_count_) {
            return uint32_t(obj_material);
        }
        if (!default_material_) {
            default_material_ = uint32_t(out_.materials.size());
            Material plain;
            plain.name = "default";
            plain.workflow = SpecularWorkflow::Phong;
            plain.specular_factor = glm::vec3(0.0f); // white, matte
            set_pbr_from_phong(plain);
            out_.materials.push_back(plain);
        }
        return *default_material_;
    }

    const import::Context& ctx_;
    const tinyobj::attrib_t& attrib_;
    bool smoothing_statements_;
    Model& out_;
    size_t material_count_ = out_.materials.size();
    std::optional<uint32_t> default_material_;
    std::unordered_map<uint64_t, glm::vec3> smooth_;
};

} // namespace

void build_meshes(const import::Context& ctx, const tinyobj::attrib_t& attrib,
                  const std::vector<tinyobj::shape_t>& shapes, bool smoothing_statements, Model& out,
                  double& tangents_ms) {
    MeshBuilder builder(ctx, attrib, smoothing_statements, out);
    for (const tinyobj::shape_t& shape : shapes) {
        builder.accumulate(shape);
    }
    for (const tinyobj::shape_t& shape : shapes) {
        builder.build(shape);
    }
    tangents_ms += builder.tangents_ms;
    out.mesh_count = uint32_t(shapes.size());
    bool any = false;
    for (const Primitive& prim : out.primitives) {
        out.bounds.min = any ? glm::min(out.bounds.min, prim.bounds.min) : prim.bounds.min;
        out.bounds.max = any ? glm::max(out.bounds.max, prim.bounds.max) : prim.bounds.max;
        any = true;
    }
}

} // namespace scene::obj
