#include "scene/import/gltf/skin.h"

#include <cmath>

#include "scene/import/gltf/accessor.h"
#include "scene/eval/skinning.h"

namespace scene::gltf {

namespace {

// How far from one a vertex's weights may sum before the warning; quantised (normalised byte)
// weights are off by a few 1/255ths. Every sum is renormalised, whether warned about or not.
constexpr float WEIGHT_SUM_TOLERANCE = 1e-2f;
constexpr uint32_t SETS = 2; // JOINTS_0/WEIGHTS_0 and JOINTS_1/WEIGHTS_1: 8 influences
} // namespace

std::vector<SkinVertex> read_skin_vertices(Context& ctx, const tinygltf::Model& model,
                                           const tinygltf::Primitive& prim, size_t count,
                                           const std::string& attr_path, uint32_t& influences) {
    influences = 0;
    std::vector<SkinVertex> skin;
    for (uint32_t set = 0; set < SETS; ++set) {
        const std::string joints_name = "JOINTS_" + std::to_string(set);
        const std::string weights_name = "WEIGHTS_" + std::to_string(set);
        auto joints = prim.attributes.find(joints_name);
        auto weights = prim.attributes.find(weights_name);
        if (joints == prim.attributes.end() && weights == prim.attributes.end())
            break;
        if (joints == prim.attributes.end() || weights == prim.attributes.end()) {
            const std::string& present = joints == prim.attributes.end() ? weights_name : joints_name;
            ctx.fail(attr_path + "." + present, "has no " + (present == joints_name ? weights_name : joints_name) +
                                                    " to pair with");
        }
        if (set > 0 && influences == 0)
            break; // _1 without _0: the rules pass has failed it already
        std::vector<float> joint_values = read_floats(ctx, model, joints->second, attr_path + "." + joints_name);
        std::vector<float> weight_values = read_floats(ctx, model, weights->second, attr_path + "." + weights_name);
        skin.resize(count);
        for (size_t v = 0; v < count; ++v) {
            for (uint32_t c = 0; c < 4; ++c) {
                const float weight = weight_values[v * 4 + c];
                if (weight < 0.0f) {
                    ctx.fail(attr_path + "." + weights_name,
                             "vertex " + std::to_string(v) + " has a negative weight");
                }
                skin[v].weights[set * 4 + c] = weight;
                skin[v].joints[set * 4 + c] = weight > 0.0f ? uint16_t(joint_values[v * 4 + c]) : uint16_t(0);
            }
        }
        influences = 4 * (set + 1);
    }
    // Sets past the eighth influence are dropped; only a weight there that is not zero matters.
    size_t dropped = 0;
    for (uint32_t set = SETS;; ++set) {
        auto weights = prim.attributes.find("WEIGHTS_" + std::to_string(set));
        if (weights == prim.attributes.end() || skin.empty())
            break;
        const std::string path = attr_path + "." + weights->first;
        for (float weight : read_floats(ctx, model, weights->second, path))
            dropped += weight != 0.0f ? 1 : 0;
    }
    if (dropped > 0) {
        ctx.warn(attr_path, std::to_string(dropped) + " weights past the first " + std::to_string(4 * SETS) +
                                " influences (WEIGHTS_" + std::to_string(SETS) + " and above) are ignored");
    }
    size_t off = 0;
    for (size_t v = 0; v < skin.size(); ++v) {
        float sum = 0.0f;
        for (float weight : skin[v].weights)
            sum += weight;
        if (!(sum > 0.0f)) {
            ctx.fail(attr_path + ".WEIGHTS_0", "vertex " + std::to_string(v) + "'s weights are all zero");
        }
        off += std::abs(sum - 1.0f) > WEIGHT_SUM_TOLERANCE ? 1 : 0;
        for (float& weight : skin[v].weights)
            weight /= sum;
    }
    if (off > 0) {
        ctx.warn(attr_path + ".WEIGHTS_0",
                 std::to_string(off) + " vertices' weights do not sum to one; renormalised");
    }
    return skin;
}

std::vector<SkinVertex> skin_vertices_at(const std::vector<SkinVertex>& skin, const std::vector<uint32_t>& indices) {
    std::vector<SkinVertex> corners;
    corners.reserve(indices.size());
    for (uint32_t index : indices)
        corners.push_back(skin[index]);
    return corners;
}

void append_skin_vertices(Model& out, uint32_t primitive, const std::vector<SkinVertex>& skin, uint32_t influences) {
    if (skin.empty())
        return;
    Primitive& prim = out.primitives[primitive];
    prim.skin_influences = influences;
    // The unskinned vertices before it get zero weights: only skinned draws read this array.
    out.skin_vertices.resize(size_t(prim.vertex_offset));
    out.skin_vertices.insert(out.skin_vertices.end(), skin.begin(), skin.end());
}

void build_skins(const Context& ctx, const tinygltf::Model& model, const LoadLimits& limits, Model& out) {
    Rig& rig = out.rig;
    for (size_t s = 0; s < model.skins.size(); ++s) {
        const tinygltf::Skin& source = model.skins[s];
        const std::string path = item("skins", s);
        if (source.joints.size() > limits.max_joints) {
            ctx.fail(path + ".joints", std::to_string(source.joints.size()) + " joints is more than the limit of " +
                                           std::to_string(limits.max_joints));
        }
        Skin skin;
        skin.name = source.name.empty() ? "skin " + std::to_string(s) : source.name;
        skin.joints.assign(source.joints.begin(), source.joints.end());
        skin.inverse_bind.assign(skin.joints.size(), glm::mat4(1.0f));
        if (source.inverseBindMatrices >= 0) {
            std::vector<float> values =
                read_floats(ctx, model, source.inverseBindMatrices, path + ".inverseBindMatrices");
            for (size_t j = 0; j < skin.joints.size(); ++j) {
                for (int c = 0; c < 4; ++c) {
                    for (int r = 0; r < 4; ++r)
                        skin.inverse_bind[j][c][r] = values[j * 16 + size_t(c * 4 + r)]; // column-major
                }
            }
        }
        skin.first_matrix = rig.joint_matrix_count;
        skin.joint_bounds.resize(skin.joints.size());
        rig.joint_matrix_count += uint32_t(skin.joints.size());
        rig.skins.push_back(std::move(skin));
    }
    bool any_skinned = false;
    for (Draw& draw : out.draws) {
        const tinygltf::Node& node = model.nodes[draw.node];
        const Primitive& prim = out.primitives[draw.primitive];
        if (node.skin < 0 || prim.skin_influences == 0)
            continue;
        Skin& skin = rig.skins[size_t(node.skin)];
        for (uint32_t v = 0; v < prim.vertex_count; ++v) {
            const size_t index = size_t(prim.vertex_offset) + v;
            const SkinVertex& vertex = out.skin_vertices[index];
            const glm::vec3& position = out.vertices[index].position;
            for (uint32_t i = 0; i < prim.skin_influences; ++i) {
                if (vertex.weights[i] == 0.0f)
                    continue;
                const uint32_t joint = vertex.joints[i];
                if (joint >= skin.joints.size()) {
                    ctx.fail(item("nodes", draw.node) + ".skin",
                             "mesh " + std::to_string(node.mesh) + " uses joint " + std::to_string(joint) + ", but skin " +
                                 std::to_string(node.skin) + " has " + std::to_string(skin.joints.size()) + " joints");
                }
                JointBounds& box = skin.joint_bounds[joint];
                box.min = box.used ? glm::min(box.min, position) : position;
                box.max = box.used ? glm::max(box.max, position) : position;
                box.used = true;
            }
        }
        // The spec: only the joint transforms place a skinned mesh; its node's transform is ignored.
        draw.skin = node.skin;
        draw.world = glm::mat4(1.0f);
        draw.mirrored = false;
        any_skinned = true;
    }
    if (any_skinned) {
        Pose rest;
        evaluate_pose(rig, {}, 0.0, rest);
        out.bounds = draw_bounds(out, rest.joint_matrices);
    }
}

} // namespace scene::gltf
