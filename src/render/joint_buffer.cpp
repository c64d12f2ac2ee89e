#include "render/joint_buffer.h"

#include <algorithm>
#include <cstring>

namespace render {

namespace {

constexpr VkMemoryPropertyFlags HOST_MEMORY = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;

} // namespace

JointBuffer::JointBuffer(const vk::Context& context, const scene::Model* model) {
    const size_t joints = model ? std::max<size_t>(model->rig.joint_matrix_count, 1) : 1;
    const size_t vertices = model ? std::max<size_t>(model->skin_vertices.size(), 1) : 1;
    for (vk::Buffer& buffer : joints_) {
        buffer = vk::Buffer(context, joints * sizeof(glm::mat4), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, HOST_MEMORY);
        std::memset(buffer.mapped(), 0, buffer.size());
    }
    // Host-visible and written in place: read once per vertex per frame, like a vertex buffer,
    // and prefers device-local memory where that is also host-visible.
    skin_vertices_ = vk::Buffer(context, vertices * sizeof(scene::SkinVertex), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                HOST_MEMORY, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    std::memset(skin_vertices_.mapped(), 0, skin_vertices_.size());
    if (model && !model->skin_vertices.empty()) {
        std::memcpy(skin_vertices_.mapped(), model->skin_vertices.data(),
                    model->skin_vertices.size() * sizeof(scene::SkinVertex));
    }
}

void JointBuffer::write(uint32_t slot, const std::vector<glm::mat4>& matrices) {
    std::memcpy(joints_[slot].mapped(), matrices.data(), matrices.size() * sizeof(glm::mat4));
}

void JointBuffer::point(vk::DescriptorWriter& writer, uint32_t slot) const {
    writer.storage_buffer(gpu::BINDING_JOINTS, joints_[slot].handle(), 0, joints_[slot].size())
        .storage_buffer(gpu::BINDING_SKIN_VERTICES, skin_vertices_.handle(), 0, skin_vertices_.size());
}

} // namespace render
