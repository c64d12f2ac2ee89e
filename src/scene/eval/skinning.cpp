#include "scene/eval/skinning.h"

namespace scene {

void joint_matrices(const Rig& rig, const std::vector<glm::mat4>& node_world, std::vector<glm::mat4>& out) {
    out.resize(rig.joint_matrix_count);
    for (const Skin& skin : rig.skins) {
        for (size_t j = 0; j < skin.joints.size(); ++j)
            out[skin.first_matrix + j] = node_world[skin.joints[j]] * skin.inverse_bind[j];
    }
}

glm::vec3 skinned_position(const SkinVertex& skin, const glm::mat4* joints, const glm::vec3& position) {
    glm::mat4 m(0.0f);
    for (int i = 0; i < 8; ++i)
        m += skin.weights[i] * joints[skin.joints[i]];
    return glm::vec3(m * glm::vec4(position, 1.0f));
}

Bounds draw_bounds(const Model& model, const std::vector<glm::mat4>& joint_matrices) {
    bool any = false;
    glm::vec3 lo(0.0f);
    glm::vec3 hi(0.0f);
    for (const Draw& draw : model.draws) {
        const Primitive& prim = model.primitives[draw.primitive];
        const glm::mat4* joints =
            draw.skin >= 0 ? &joint_matrices[model.rig.skins[size_t(draw.skin)].first_matrix] : nullptr;
        for (uint32_t v = 0; v < prim.vertex_count; ++v) {
            const size_t index = size_t(prim.vertex_offset) + v;
            const glm::vec3& position = model.vertices[index].position;
            const glm::vec3 p = joints ? skinned_position(model.skin_vertices[index], joints, position)
                                       : glm::vec3(draw.world * glm::vec4(position, 1.0f));
            lo = any ? glm::min(lo, p) : p;
            hi = any ? glm::max(hi, p) : p;
            any = true;
        }
    }
    return {lo, hi};
}

void extend_by_box(const glm::mat4& m, const glm::vec3& box_min, const glm::vec3& box_max, glm::vec3& lo,
                   glm::vec3& hi) {
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 local(corner & 1 ? box_max.x : box_min.x, corner & 2 ? box_max.y : box_min.y,
                              corner & 4 ? box_max.z : box_min.z);
        const glm::vec3 p = glm::vec3(m * glm::vec4(local, 1.0f));
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
}

void extend_by_skin(const Skin& skin, const std::vector<glm::mat4>& joint_matrices, glm::vec3& lo, glm::vec3& hi) {
    for (size_t j = 0; j < skin.joints.size(); ++j) {
        const JointBounds& box = skin.joint_bounds[j];
        if (box.used)
            extend_by_box(joint_matrices[skin.first_matrix + j], box.min, box.max, lo, hi);
    }
}

} // namespace scene
