// The draws of a model in the order the renderer records them: opaque before alpha-masked (early
// depth first), grouped by material; blended ones sorted back to front from the eye each frame.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "interface.h"
#include "render/gpu_model.h"
#include "scene/model.h"

namespace render {

struct DrawStats {
    uint32_t draw_calls = 0;
    uint64_t triangles = 0;
};

// Where a draw's vertices come from: the model's vertex buffer, or for a morphed draw this
// frame's blend (render/morph_buffers.h), bound at `offset` and drawn with `vertex_offset`.
struct VertexSource {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceSize offset = 0;
    int32_t vertex_offset = 0;
};

struct PreparedDraw {
    gpu::DrawPush push; // model and normal matrices
    uint32_t primitive;
    uint32_t material;
    uint32_t node;      // the glTF node placing it (scene::Draw::node)
    bool mirrored;      // the world matrix flips the winding
    glm::vec3 center;   // world-space centre of the primitive's bounds, for sorting blended draws
    VertexSource vertices;
    int32_t morphed;    // its place among the model's morphed draws (render/morph_buffers.h), or -1
    uint32_t skin_influences; // 0: placed by `push.model`; 4 or 8: by its skin's joints (skinning.glsl)
};

class DrawList {
public:
    DrawList(const scene::Model& model, const GpuModel& gpu_model);

    const std::vector<PreparedDraw>& opaque() const { return opaque_; }
    // Places every draw by its node's world matrix in `pose` (an animated frame). The rest pose
    // is what the constructor prepared; a draw posed once stays posed until the next call.
    // Skinned draws stay as they are: the pose's joint matrices place their vertices.
    void place(const scene::Pose& pose, const scene::Model& model);
    // Points every morphed draw at its blend in `sources` (indexed by PreparedDraw::morphed).
    void use_morphed_vertices(std::span<const VertexSource> sources);
    // The blended draws, farthest centre from `eye` first (sorted in place: no allocation).
    std::span<const PreparedDraw> blended_back_to_front(const glm::vec3& eye);

private:
    std::vector<PreparedDraw> opaque_;
    std::vector<PreparedDraw> blended_;
};

// Records a model's draws into one command buffer, for the lit pass and the shadow passes alike:
// the index buffer is bound once, a pipeline, material set or vertex buffer only when it differs
// from the draw before; cull mode, winding and push constants are set for every draw.
class DrawRecorder {
public:
    DrawRecorder(VkCommandBuffer cmd, VkPipelineLayout layout, const scene::Model& model, const GpuModel& gpu_model);

    // One indexed draw of `prepared` with `pipeline`. `reverse_winding` turns its front faces the
    // other way on top of its own mirroring; `first_instance` reaches the shaders as the instance
    // index.
    void draw(const PreparedDraw& prepared, VkPipeline pipeline, bool reverse_winding = false,
              uint32_t first_instance = 0);
    const DrawStats& stats() const { return stats_; }

private:
    VkCommandBuffer cmd_;
    VkPipelineLayout layout_;
    const scene::Model& model_;
    const GpuModel& gpu_model_;
    VkPipeline bound_pipeline_ = VK_NULL_HANDLE;
    uint32_t bound_material_ = UINT32_MAX;
    VertexSource bound_vertices_;
    DrawStats stats_;
};

} // namespace render
