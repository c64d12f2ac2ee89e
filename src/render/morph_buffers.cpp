#include "render/morph_buffers.h"
#include "base/stopwatch.h"

#include <algorithm>

namespace render {

MorphBuffers::MorphBuffers(const vk::Context& context, const scene::Model& model) : model_(model) {
    uint32_t vertices = 0;
    for (const scene::Draw& draw : model.draws) {
        const scene::Primitive& primitive = model.primitives[draw.primitive];
        if (primitive.morph >= 0) {
            draws_.push_back({draw.primitive, draw.node, vertices});
            vertices += primitive.vertex_count;
        }
    }
    if (draws_.empty())
        return;
    for (Slot& slot : slots_) {
        slot.buffer = vk::Buffer(context, VkDeviceSize(vertices) * sizeof(scene::Vertex),
                                 VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                 VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
        for (const MorphedDraw& draw : draws_) {
            // Bound at the draw's first vertex, so the primitive's own indices address it directly.
            slot.sources.push_back({slot.buffer.handle(), VkDeviceSize(draw.first_vertex) * sizeof(scene::Vertex), 0});
        }
    }
}

std::span<const VertexSource> MorphBuffers::update(uint32_t slot_index, std::span<const float> weights) {
    Slot& slot = slots_[slot_index];
    last_blend_ms_ = 0;
    if (slot.blended && std::equal(weights.begin(), weights.end(), slot.weights.begin(), slot.weights.end()))
        return slot.sources;
    const base::Stopwatch watch;
    auto* out = static_cast<scene::Vertex*>(slot.buffer.mapped());
    for (const MorphedDraw& draw : draws_) {
        const scene::Primitive& primitive = model_.primitives[draw.primitive];
        const scene::NodeRest& node = model_.rig.nodes[draw.node];
        scene::blend_morph(model_.morphs[size_t(primitive.morph)], &model_.vertices[size_t(primitive.vertex_offset)],
                           weights.subspan(node.weights_offset, node.weight_count), out + draw.first_vertex);
    }
    slot.weights.assign(weights.begin(), weights.end());
    slot.blended = true;
    last_blend_ms_ = watch.ms();
    return slot.sources;
}

} // namespace render
