// The storage buffers skinned draws read (shaders_glsl/skinning.glsl): every skin's joint
// matrices, one buffer per frame in flight (written by the CPU each frame while the other slot's
// frame may still read its own), and the model's skin vertices (written once). Set 0's
// BINDING_JOINTS and BINDING_SKIN_VERTICES point at them.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "interface.h"
#include "scene/model.h"
#include "vk/context.h"
#include "vk/descriptors.h"
#include "vk/resources.h"

namespace render {

class JointBuffer {
public:
    // Sized for `model`'s joints and skin vertices; null (no model yet) or a model without skins
    // gets one-element buffers, so that set 0 is always complete for the pipelines that declare
    // the bindings (every lit one: the unskinned ones never read them).
    JointBuffer(const vk::Context& context, const scene::Model* model);

    // Copies this frame's joint matrices into slot `slot`'s buffer (the slot's fence has signalled).
    void write(uint32_t slot, const std::vector<glm::mat4>& matrices);
    // Adds set 0's two skin bindings for slot `slot` to `writer`.
    void point(vk::DescriptorWriter& writer, uint32_t slot) const;

private:
    std::array<vk::Buffer, gpu::FRAMES_IN_FLIGHT> joints_;
    vk::Buffer skin_vertices_;
};

} // namespace render
