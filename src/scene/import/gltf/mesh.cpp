#include "scene/import/gltf/mesh.h"

#include <limits>
#include <optional>

#include "base/stopwatch.h"
#include "scene/import/gltf/accessor.h"
#include "scene/import/gltf/morph.h"
#include "scene/import/gltf/skin.h"
#include "scene/import/primitive_append.h"
#include "scene/import/tangents.h"

namespace scene::gltf {

namespace {

constexpr int MODE_TRIANGLES = 4;
constexpr int MODE_TRIANGLE_STRIP = 5;

constexpr int BYTE = TINYGLTF_COMPONENT_TYPE_BYTE;
constexpr int UBYTE = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
constexpr int SHORT = TINYGLTF_COMPONENT_TYPE_SHORT;
constexpr int USHORT = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
constexpr int UINT = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
constexpr int FLOAT = TINYGLTF_COMPONENT_TYPE_FLOAT;

// Storage allowed per attribute: the core spec plus KHR_mesh_quantization.
const std::initializer_list<ComponentRule> POSITION_RULES{{FLOAT, false}, {BYTE, false},   {BYTE, true},
                                                          {UBYTE, false}, {UBYTE, true},   {SHORT, false},
                                                          {SHORT, true},  {USHORT, false}, {USHORT, true}};
const std::initializer_list<ComponentRule> DIRECTION_RULES{{FLOAT, false}, {BYTE, true}, {SHORT, true}};
const std::initializer_list<ComponentRule> TEXCOORD_RULES = POSITION_RULES;
const std::initializer_list<ComponentRule> COLOR_RULES{{FLOAT, false}, {UBYTE, true}, {USHORT, true}};

constexpr float MIN_NORMAL_LENGTH_SQ = 1e-12f;

const char* const TEXCOORD_NAMES[2] = {"TEXCOORD_0", "TEXCOORD_1"};

// The triangle list of a primitive's (possibly implicit) index sequence, per the glTF spec's
// definitions of strips (winding alternates) and fans.
std::vector<uint32_t> to_triangle_list(const Context& ctx, int mode, std::vector<uint32_t> seq,
                                       const std::string& path) {
    if (mode == MODE_TRIANGLES) {
        if (seq.size() % 3 != 0) {
            ctx.fail(path,
                     std::to_string(seq.size()) + " vertices/indices is not a multiple of 3 for TRIANGLES");
        }
        return seq;
    }
    std::vector<uint32_t> out;
    for (size_t i = 0; i + 2 < seq.size(); ++i) {
        if (mode == MODE_TRIANGLE_STRIP) {
            // p_i = {v_i, v_(i+(1+i%2)), v_(i+(2-i%2))}
            out.insert(out.end(), {seq[i], seq[i + 1 + i % 2], seq[i + 2 - i % 2]});
        } else {
            // TRIANGLE_FAN (6), the only mode left: p_i = {v_(i+1), v_(i+2), v_0}
            out.insert(out.end(), {seq[i + 1], seq[i + 2], seq[0]});
        }
    }
    return out;
}

glm::vec3 face_normal(const std::vector<Vertex>& v, const uint32_t* tri) {
    return glm::cross(v[tri[1]].position - v[tri[0]].position, v[tri[2]].position - v[tri[0]].position);
}

glm::vec3 unit_or_z(glm::vec3 n) {
    return glm::dot(n, n) > MIN_NORMAL_LENGTH_SQ ? glm::normalize(n) : glm::vec3(0.0f, 0.0f, 1.0f);
}

class PrimitiveBuilder {
public:
    PrimitiveBuilder(Context& ctx, const tinygltf::Model& model, const LoadOptions& options, Model& out)
        : ctx_(ctx), model_(model), options_(options), out_(out) {}

    double tangents_ms = 0;
    size_t skipped = 0;

    std::optional<uint32_t> build(const tinygltf::Mesh& mesh, const tinygltf::Primitive& prim,
                                  const std::string& path) {
        if (prim.mode >= 0 && prim.mode < MODE_TRIANGLES) {
            ++skipped;
            return std::nullopt;
        }
        std::string attr_path = path + ".attributes";
        auto attribute = [&](const char* name) {
            auto it = prim.attributes.find(name);
            return it == prim.attributes.end() ? -1 : it->second;
        };
        int position = attribute("POSITION");
        if (position < 0) {
            ctx_.fail(attr_path, "POSITION is required");
        }
        size_t count = model_.accessors[size_t(position)].count;
        for (const auto& [name, accessor] : prim.attributes) {
            if (model_.accessors[size_t(accessor)].count != count) {
                ctx_.fail(attr_path + "." + name,
                          "count " + std::to_string(model_.accessors[size_t(accessor)].count) +
                              " differs from POSITION's " + std::to_string(count));
            }
        }
        // What this primitive allocates, charged before it is: a tiny file can name one big
        // accessor (or one without a bufferView, all zeros) from any number of primitives.
        const bool strip_or_fan = prim.mode > MODE_TRIANGLES; // 5 and 6: up to three indices per index
        const uint64_t index_count =
            (prim.indices >= 0 ? model_.accessors[size_t(prim.indices)].count : count) * (strip_or_fan ? 3 : 1);
        charge_geometry(uint64_t(count) * sizeof(Vertex) + index_count * sizeof(uint32_t), path,
                        std::to_string(count) + " vertices and " + std::to_string(index_count) + " indices");
        std::vector<Vertex> vertices(count);
        read_into(position, attr_path + ".POSITION", {TINYGLTF_TYPE_VEC3}, POSITION_RULES,
                  [&](size_t i, const float* p) {
                      vertices[i].position = {p[0], p[1], p[2]};
                  });
        for (uint32_t set = 0; set < 2; ++set) {
            read_into(attribute(TEXCOORD_NAMES[set]), attr_path + "." + TEXCOORD_NAMES[set],
                      {TINYGLTF_TYPE_VEC2}, TEXCOORD_RULES, [&](size_t i, const float* p) {
                          (set == 0 ? vertices[i].uv0 : vertices[i].uv1) = {p[0], p[1]};
                      });
        }
        int color = attribute("COLOR_0");
        bool color_rgb = color >= 0 && model_.accessors[size_t(color)].type == TINYGLTF_TYPE_VEC3;
        read_into(color, attr_path + ".COLOR_0", {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4}, COLOR_RULES,
                  [&](size_t i, const float* p) {
                      vertices[i].color = {p[0], p[1], p[2], color_rgb ? 1.0f : p[3]};
                  });
        uint32_t influences = 0;
        std::vector<SkinVertex> skin = read_skin_vertices(ctx_, model_, prim, count, attr_path, influences);

        std::vector<uint32_t> sequence = read_indices(prim, count, path);
        std::vector<uint32_t> indices =
            to_triangle_list(ctx_, prim.mode < 0 ? MODE_TRIANGLES : prim.mode, std::move(sequence), path);
        std::optional<MorphTargets> morph =
            read_morph_targets(ctx_, model_, prim, path, uint32_t(count), morph_budget_);

        int normal = attribute("NORMAL");
        if (normal >= 0) {
            read_into(normal, attr_path + ".NORMAL", {TINYGLTF_TYPE_VEC3}, DIRECTION_RULES,
                      [&](size_t i, const float* p) {
                          vertices[i].normal = {p[0], p[1], p[2]};
                      });
            repair_normals(vertices, indices, attr_path + ".NORMAL");
        } else {
            if (morph) {
                remap_morph_targets(*morph, indices); // flat_normals gives vertex i the old indices[i]
            }
            if (!skin.empty()) {
                skin = skin_vertices_at(skin, indices); // flat_normals gives each corner its own vertex
            }
            charge_geometry(uint64_t(indices.size()) * sizeof(Vertex), path,
                            std::to_string(indices.size()) + " flat-shaded corners");
            flat_normals(vertices, indices);
        }

        Primitive out;
        out.mesh_name = mesh.name;
        out.material = material_index(prim.material);
        const Material& material = out_.materials[out.material];
        check_texcoords(material, attribute("TEXCOORD_0") >= 0, attribute("TEXCOORD_1") >= 0, path);

        int tangent = attribute("TANGENT");
        if (tangent >= 0 && !(options_.recompute_tangents && material.normal.valid())) {
            read_into(tangent, attr_path + ".TANGENT", {TINYGLTF_TYPE_VEC4}, DIRECTION_RULES,
                      [&](size_t i, const float* p) {
                          glm::vec3 t = {p[0], p[1], p[2]};
                          t = glm::dot(t, t) > MIN_NORMAL_LENGTH_SQ
                                  ? glm::normalize(t)
                                  : import::any_perpendicular(vertices[i].normal);
                          vertices[i].tangent = glm::vec4(t, p[3] < 0.0f ? -1.0f : 1.0f);
                      });
            out.tangents_from_file = true;
        } else if (material.normal.valid()) {
            base::Stopwatch watch;
            import::generate_tangents(vertices, indices, material.normal.texcoord,
                                      material.normal.transform_row0, material.normal.transform_row1);
            tangents_ms += watch.ms();
            out.tangents_generated = true;
        }
        import::make_tangents_usable(vertices);
        if (morph) {
            if (!out.tangents_from_file) {
                morph->tangents.clear(); // deltas of tangents that were generated instead of read
            }
            out.morph = int32_t(out_.morphs.size());
            out_.morphs.push_back(std::move(*morph));
        }
        uint32_t index = append(std::move(out), vertices, indices, path);
        append_skin_vertices(out_, index, skin, influences);
        return index;
    }

    uint32_t material_index(int gltf_material) {
        if (gltf_material >= 0) {
            return uint32_t(gltf_material);
        }
        if (!default_material_) {
            default_material_ = uint32_t(out_.materials.size());
            Material fallback;
            fallback.name = "default";
            fallback.metallic_factor = 0.0f; // a plain diffuse surface, not a mirror
            out_.materials.push_back(fallback);
        }
        return *default_material_;
    }

private:
    void charge_geometry(uint64_t bytes, const std::string& path, const std::string& what) {
        if (bytes > geometry_budget_) {
            ctx_.fail(path, what + " take the model's vertices and indices over the limit of " +
                                std::to_string(options_.limits.max_total_bytes) + " bytes");
        }
        geometry_budget_ -= bytes;
    }

    template <class Store>
    void read_into(int accessor, const std::string& path, std::initializer_list<int> types,
                   std::initializer_list<ComponentRule> rules, Store store) {
        if (accessor < 0) {
            return;
        }
        expect_format(ctx_, model_, accessor, path, types, rules);
        std::vector<float> values = read_floats(ctx_, model_, accessor, path);
        size_t n = size_t(component_count(model_.accessors[size_t(accessor)].type));
        for (size_t i = 0; i * n < values.size(); ++i) {
            store(i, &values[i * n]);
        }
    }

    std::vector<uint32_t> read_indices(const tinygltf::Primitive& prim, size_t vertex_count,
                                       const std::string& path) {
        std::vector<uint32_t> seq;
        if (prim.indices < 0) {
            seq.resize(vertex_count);
            for (size_t i = 0; i < vertex_count; ++i) {
                seq[i] = uint32_t(i);
            }
            return seq;
        }
        std::string index_path = path + ".indices";
        expect_format(ctx_, model_, prim.indices, index_path, {TINYGLTF_TYPE_SCALAR},
                      {{UBYTE, false}, {USHORT, false}, {UINT, false}});
        seq = read_uints(model_, prim.indices);
        // The largest value of the index type is the primitive restart value, which glTF forbids.
        int component_type = model_.accessors[size_t(prim.indices)].componentType;
        uint32_t restart = uint32_t((uint64_t(1) << (8 * component_size(component_type))) - 1);
        for (uint32_t index : seq) {
            if (index >= vertex_count) {
                ctx_.fail(index_path, "index " + std::to_string(index) + " >= vertex count " +
                                          std::to_string(vertex_count));
            }
            if (index == restart) {
                ctx_.fail(index_path, "index " + std::to_string(index) + " is the primitive restart value of " +
                                          component_name(component_type));
            }
        }
        return seq;
    }

    // Normalises supplied normals; zero-length ones (a broken file) get the area-weighted
    // normal of the faces that use them.
    void repair_normals(std::vector<Vertex>& vertices, const std::vector<uint32_t>& indices,
                        const std::string& path) {
        std::vector<bool> bad(vertices.size(), false);
        size_t bad_count = 0;
        for (size_t i = 0; i < vertices.size(); ++i) {
            glm::vec3 n = vertices[i].normal;
            bad[i] = !(glm::dot(n, n) > MIN_NORMAL_LENGTH_SQ);
            bad_count += bad[i] ? 1 : 0;
            vertices[i].normal = bad[i] ? glm::vec3(0.0f) : glm::normalize(n);
        }
        if (bad_count == 0) {
            return;
        }
        for (size_t t = 0; t + 2 < indices.size(); t += 3) {
            glm::vec3 n = face_normal(vertices, &indices[t]);
            for (size_t k = 0; k < 3; ++k) {
                if (bad[indices[t + k]]) {
                    vertices[indices[t + k]].normal += n;
                }
            }
        }
        for (size_t i = 0; i < vertices.size(); ++i) {
            if (bad[i]) {
                vertices[i].normal = unit_or_z(vertices[i].normal);
            }
        }
        ctx_.warn(path, std::to_string(bad_count) + " zero-length normals replaced by face normals");
    }

    // glTF: without NORMAL, clients compute flat normals, so each triangle gets its own vertices.
    static void flat_normals(std::vector<Vertex>& vertices, std::vector<uint32_t>& indices) {
        std::vector<Vertex> split;
        split.reserve(indices.size());
        for (size_t t = 0; t + 2 < indices.size(); t += 3) {
            glm::vec3 n = unit_or_z(face_normal(vertices, &indices[t]));
            for (size_t k = 0; k < 3; ++k) {
                split.push_back(vertices[indices[t + k]]);
                split.back().normal = n;
            }
        }
        for (size_t i = 0; i < indices.size(); ++i) {
            indices[i] = uint32_t(i);
        }
        vertices = std::move(split);
    }

    void check_texcoords(const Material& material, bool has_uv0, bool has_uv1, const std::string& path) {
        for (const TextureRef* ref :
             {&material.diffuse, &material.specular, &material.normal, &material.emissive}) {
            if (ref->valid() && !(ref->texcoord == 0 ? has_uv0 : has_uv1)) {
                ctx_.warn(path, "its material samples " + std::string(TEXCOORD_NAMES[ref->texcoord]) +
                                    ", which the primitive lacks; those textures read UV (0, 0)");
                return;
            }
        }
    }

    uint32_t append(Primitive prim, const std::vector<Vertex>& vertices, const std::vector<uint32_t>& indices,
                    const std::string& path) {
        return import::append_primitive(ctx_, path, std::move(prim), vertices, indices, out_);
    }

    Context& ctx_;
    const tinygltf::Model& model_;
    const LoadOptions& options_;
    Model& out_;
    std::optional<uint32_t> default_material_;
    uint64_t morph_budget_ = options_.limits.max_total_bytes; // what all morph deltas may take
    uint64_t geometry_budget_ = options_.limits.max_total_bytes; // what all vertices and indices may take
};

} // namespace

std::vector<std::vector<uint32_t>> build_meshes(Context& ctx, const tinygltf::Model& model,
                                                const LoadOptions& options, Model& out, double& tangents_ms) {
    PrimitiveBuilder builder(ctx, model, options, out);
    std::vector<std::vector<uint32_t>> meshes(model.meshes.size());
    for (size_t m = 0; m < model.meshes.size(); ++m) {
        const tinygltf::Mesh& mesh = model.meshes[m];
        for (size_t p = 0; p < mesh.primitives.size(); ++p) {
            std::string path = item("meshes", m) + "." + item("primitives", p);
            if (std::optional<uint32_t> prim = builder.build(mesh, mesh.primitives[p], path)) {
                meshes[m].push_back(*prim);
            }
        }
    }
    if (builder.skipped > 0) {
        ctx.warn("meshes", "skipped " + std::to_string(builder.skipped) +
                               " POINTS/LINES primitive(s): only triangles are drawn");
    }
    tangents_ms += builder.tangents_ms;
    return meshes;
}

} // namespace scene::gltf
