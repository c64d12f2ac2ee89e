// render::MorphBuffers: the blended vertices of a model's morphed draws, one host-visible vertex
// buffer per frame in flight. Blending runs on the CPU (docs/morph-targets.md): the
// vertex shader and its layout stay as they are, so models without morph targets pay nothing.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "interface.h"
#include "render/draw_list.h"
#include "scene/model.h"
#include "vk/context.h"
#include "vk/resources.h"

namespace render {

class MorphBuffers {
public:
    // Numbers the model's morphed draws in model.draws order (as DrawList does) and makes their
    // buffers; a model without morph targets gets none.
    MorphBuffers(const vk::Context& context, const scene::Model& model);

    bool empty() const { return draws_.empty(); }
    // Blends every morphed draw with `weights` (laid out like scene::Rig::rest_weights) into the
    // slot's buffer, unless the slot already holds those weights, and returns where each morphed
    // draw's vertices now are. The caller has waited for the slot's last frame (FrameRing::begin),
    // so no frame in flight reads what this writes; host-coherent writes before the submit are
    // visible to it.
    std::span<const VertexSource> update(uint32_t slot, std::span<const float> weights);
    // CPU time of the last update's blend (0 when it found the slot up to date), for `vkphong bench`.
    double last_blend_ms() const { return last_blend_ms_; }

private:
    struct MorphedDraw {
        uint32_t primitive;
        uint32_t node;
        uint32_t first_vertex; // in each slot's buffer
    };
    struct Slot {
        vk::Buffer buffer; // persistently mapped
        std::vector<float> weights; // what it was last blended with
        bool blended = false;
        std::vector<VertexSource> sources;
    };

    const scene::Model& model_;
    std::vector<MorphedDraw> draws_;
    std::array<Slot, gpu::FRAMES_IN_FLIGHT> slots_;
    double last_blend_ms_ = 0;
};

} // namespace render
