#include "render/draw_list.h"

#include <algorithm>
#include <utility>

namespace render {
namespace {

gpu::DrawPush draw_push(const glm::mat4& world) {
    gpu::DrawPush push{};
    push.model = world;
    glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(world)));
    for (int i = 0; i < 3; ++i)
        push.normal_matrix[i] = glm::vec4(normal_matrix[i], 0.0f);
    push.normal_matrix[0].w = glm::determinant(glm::mat3(world)) < 0.0f ? -1.0f : 1.0f;
    return push;
}

// A skinned draw: identity model matrix (the joint matrices are in world space), the index of its
// skin's first joint matrix and what to add to gl_VertexIndex to find its skin vertices, for
// skinning.glsl.
gpu::DrawPush skin_push(const scene::Skin& skin, int32_t skin_vertex_base) {
    gpu::DrawPush push = draw_push(glm::mat4(1.0f));
    push.normal_matrix[1].w = float(skin.first_matrix);
    push.normal_matrix[2].w = float(skin_vertex_base);
    return push;
}

} // namespace

DrawList::DrawList(const scene::Model& model, const GpuModel& gpu_model) {
    const std::vector<GpuMaterial>& materials = gpu_model.materials();
    int32_t morphed = 0; // numbered in model.draws order, as MorphBuffers numbers them
    for (const scene::Draw& draw : model.draws) {
        const scene::Primitive& primitive = model.primitives[draw.primitive];
        const bool skinned = draw.skin >= 0;
        // A morphed draw reads its blend from vertex 0 of its own buffer (vertexOffset 0), so its
        // skin vertices start at the primitive's own offset instead of at gl_VertexIndex's base.
        const int32_t skin_base = primitive.morph >= 0 ? primitive.vertex_offset : 0;
        PreparedDraw prepared{skinned ? skin_push(model.rig.skins[size_t(draw.skin)], skin_base)
                                      : draw_push(draw.world),
                              draw.primitive,
                              primitive.material,
                              draw.node,
                              draw.mirrored,
                              glm::vec3(draw.world * glm::vec4(primitive.bounds.center(), 1.0f)),
                              {gpu_model.vertices().handle(), 0, primitive.vertex_offset},
                              primitive.morph >= 0 ? morphed++ : -1,
                              skinned ? primitive.skin_influences : 0u};
        (materials[primitive.material].alpha_mode == scene::AlphaMode::Blend ? blended_ : opaque_)
            .push_back(prepared);
    }
    std::stable_sort(opaque_.begin(), opaque_.end(), [&](const PreparedDraw& a, const PreparedDraw& b) {
        auto key = [&](const PreparedDraw& d) {
            return std::pair(materials[d.material].alpha_mode == scene::AlphaMode::Mask, d.material);
        };
        return key(a) < key(b);
    });
}

void DrawList::place(const scene::Pose& pose, const scene::Model& model) {
    for (std::vector<PreparedDraw>* list : {&opaque_, &blended_}) {
        for (PreparedDraw& prepared : *list) {
            if (prepared.skin_influences > 0)
                continue;
            const glm::mat4& world = pose.node_world[prepared.node];
            prepared.push = draw_push(world);
            prepared.mirrored = glm::determinant(glm::mat3(world)) < 0.0f;
            prepared.center =
                glm::vec3(world * glm::vec4(model.primitives[prepared.primitive].bounds.center(), 1.0f));
        }
    }
}

void DrawList::use_morphed_vertices(std::span<const VertexSource> sources) {
    for (std::vector<PreparedDraw>* list : {&opaque_, &blended_}) {
        for (PreparedDraw& prepared : *list) {
            if (prepared.morphed >= 0)
                prepared.vertices = sources[size_t(prepared.morphed)];
        }
    }
}

std::span<const PreparedDraw> DrawList::blended_back_to_front(const glm::vec3& eye) {
    std::sort(blended_.begin(), blended_.end(), [&](const PreparedDraw& a, const PreparedDraw& b) {
        return glm::dot(a.center - eye, a.center - eye) > glm::dot(b.center - eye, b.center - eye);
    });
    return blended_;
}

DrawRecorder::DrawRecorder(VkCommandBuffer cmd, VkPipelineLayout layout, const scene::Model& model,
                           const GpuModel& gpu_model)
    : cmd_(cmd), layout_(layout), model_(model), gpu_model_(gpu_model) {
    vkCmdBindIndexBuffer(cmd, gpu_model.indices().handle(), 0, VK_INDEX_TYPE_UINT32);
}

void DrawRecorder::draw(const PreparedDraw& prepared, VkPipeline pipeline, bool reverse_winding,
                        uint32_t first_instance) {
    const GpuMaterial& material = gpu_model_.materials()[prepared.material];
    if (pipeline != bound_pipeline_) {
        vkCmdBindPipeline(cmd_, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
        bound_pipeline_ = pipeline;
    }
    if (prepared.material != bound_material_) {
        vkCmdBindDescriptorSets(cmd_, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, gpu::SET_MATERIAL, 1,
                                &material.set, 0, nullptr);
        bound_material_ = prepared.material;
    }
    const VertexSource& vertices = prepared.vertices;
    if (vertices.buffer != bound_vertices_.buffer || vertices.offset != bound_vertices_.offset) {
        vkCmdBindVertexBuffers(cmd_, 0, 1, &vertices.buffer, &vertices.offset);
        bound_vertices_ = vertices;
    }
    vkCmdSetCullMode(cmd_, material.double_sided() ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT);
    // glTF front faces are counter-clockwise; the projection's Y flip keeps that true in Vulkan's
    // framebuffer space, and a mirroring world matrix reverses it.
    const bool clockwise = prepared.mirrored != reverse_winding;
    vkCmdSetFrontFace(cmd_, clockwise ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE);
    vkCmdPushConstants(cmd_, layout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof(prepared.push), &prepared.push);
    const scene::Primitive& primitive = model_.primitives[prepared.primitive];
    vkCmdDrawIndexed(cmd_, primitive.index_count, 1, primitive.first_index, vertices.vertex_offset,
                     first_instance);
    ++stats_.draw_calls;
    stats_.triangles += primitive.index_count / 3;
}

} // namespace render
