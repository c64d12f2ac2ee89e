#include "scene/import/gltf/morph.h"

#include "scene/import/gltf/accessor.h"

namespace scene::gltf {

namespace {

constexpr int BYTE = TINYGLTF_COMPONENT_TYPE_BYTE;
constexpr int SHORT = TINYGLTF_COMPONENT_TYPE_SHORT;
constexpr int FLOAT = TINYGLTF_COMPONENT_TYPE_FLOAT;

// Target storage the core spec and KHR_mesh_quantization allow: float, or signed 8/16-bit
// integers (normalized; position deltas may also be plain).
const std::initializer_list<ComponentRule> POSITION_DELTA_RULES{
    {FLOAT, false}, {BYTE, false}, {BYTE, true}, {SHORT, false}, {SHORT, true}};
const std::initializer_list<ComponentRule> DIRECTION_DELTA_RULES{{FLOAT, false}, {BYTE, true}, {SHORT, true}};

} // namespace

std::optional<MorphTargets> read_morph_targets(const Context& ctx, const tinygltf::Model& model,
                                               const tinygltf::Primitive& prim, const std::string& path,
                                               uint32_t vertex_count, uint64_t& budget) {
    if (prim.targets.empty()) {
        return std::nullopt;
    }
    MorphTargets out;
    out.target_count = uint32_t(prim.targets.size());
    out.vertex_count = vertex_count;
    struct Channel {
        const char* name;
        std::vector<glm::vec3>& deltas;
        std::initializer_list<ComponentRule> rules;
    };
    for (Channel channel : {Channel{"POSITION", out.positions, POSITION_DELTA_RULES},
                            Channel{"NORMAL", out.normals, DIRECTION_DELTA_RULES},
                            Channel{"TANGENT", out.tangents, DIRECTION_DELTA_RULES}}) {
        bool any = false;
        for (const auto& target : prim.targets) {
            any = any || target.count(channel.name) > 0;
        }
        if (!any) {
            continue;
        }
        const uint64_t bytes = uint64_t(out.target_count) * vertex_count * sizeof(glm::vec3);
        if (bytes > budget) {
            ctx.fail(path + ".targets", std::string(channel.name) + " deltas of " + std::to_string(out.target_count) +
                                            " targets exceed the byte limit");
        }
        budget -= bytes;
        // A target without this attribute leaves it unchanged: its deltas stay zero.
        channel.deltas.assign(size_t(out.target_count) * vertex_count, glm::vec3(0.0f));
        for (size_t t = 0; t < prim.targets.size(); ++t) {
            auto it = prim.targets[t].find(channel.name);
            if (it == prim.targets[t].end()) {
                continue;
            }
            const std::string target_path = path + "." + item("targets", t) + "." + channel.name;
            expect_format(ctx, model, it->second, target_path, {TINYGLTF_TYPE_VEC3}, channel.rules);
            std::vector<float> values = read_floats(ctx, model, it->second, target_path);
            for (size_t v = 0; v < vertex_count; ++v) {
                channel.deltas[t * vertex_count + v] = {values[3 * v], values[3 * v + 1], values[3 * v + 2]};
            }
        }
    }
    compute_delta_extent(out);
    return out;
}

void remap_morph_targets(MorphTargets& targets, const std::vector<uint32_t>& old_of_new) {
    const size_t old_count = targets.vertex_count;
    for (std::vector<glm::vec3>* deltas : {&targets.positions, &targets.normals, &targets.tangents}) {
        if (deltas->empty()) {
            continue;
        }
        std::vector<glm::vec3> remapped(targets.target_count * old_of_new.size());
        for (size_t t = 0; t < targets.target_count; ++t) {
            for (size_t i = 0; i < old_of_new.size(); ++i) {
                remapped[t * old_of_new.size() + i] = (*deltas)[t * old_count + old_of_new[i]];
            }
        }
        *deltas = std::move(remapped);
    }
    targets.vertex_count = uint32_t(old_of_new.size());
}

void build_morph_weights(const tinygltf::Model& model, Model& out) {
    for (size_t n = 0; n < model.nodes.size(); ++n) {
        const tinygltf::Node& node = model.nodes[n];
        if (node.mesh < 0) {
            continue;
        }
        const tinygltf::Mesh& mesh = model.meshes[size_t(node.mesh)];
        // rules.cpp: every primitive has the same target count, and weights match it.
        const size_t count = mesh.primitives.empty() ? 0 : mesh.primitives[0].targets.size();
        if (count == 0) {
            continue;
        }
        NodeRest& rest = out.rig.nodes[n];
        rest.weights_offset = uint32_t(out.rig.rest_weights.size());
        rest.weight_count = uint32_t(count);
        const std::vector<double>& weights = !node.weights.empty() ? node.weights : mesh.weights;
        for (size_t t = 0; t < count; ++t) {
            out.rig.rest_weights.push_back(weights.empty() ? 0.0f : float(weights[t]));
        }
    }
    // The rest shape is the weighted one: frame it, not the base mesh.
    std::vector<Vertex> blended;
    for (const Draw& draw : out.draws) {
        const Primitive& prim = out.primitives[draw.primitive];
        if (prim.morph < 0) {
            continue;
        }
        const NodeRest& rest = out.rig.nodes[draw.node];
        blended.resize(prim.vertex_count);
        blend_morph(out.morphs[size_t(prim.morph)], &out.vertices[size_t(prim.vertex_offset)],
                    {out.rig.rest_weights.data() + rest.weights_offset, rest.weight_count}, blended.data());
        for (const Vertex& v : blended) {
            const glm::vec3 p = glm::vec3(draw.world * glm::vec4(v.position, 1.0f));
            out.bounds.min = glm::min(out.bounds.min, p);
            out.bounds.max = glm::max(out.bounds.max, p);
        }
    }
}

} // namespace scene::gltf
