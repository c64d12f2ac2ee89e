// Skinning on the CPU side (the glTF 2.0 spec's "Skins"): joint matrices from node world
// matrices, and the bounds of skinned draws. The vertices themselves are skinned on the GPU
// (shaders_glsl/skinning.glsl); this file bounds and frames them.
#pragma once
#include <vector>

#include <glm/glm.hpp>

#include "scene/model.h"

namespace scene {

// Every skin's joint matrices, world(joint j) * inverse_bind[j], at Skin::first_matrix in `out`
// (resized to Rig::joint_matrix_count; its allocation is kept between calls).
void joint_matrices(const Rig& rig, const std::vector<glm::mat4>& node_world, std::vector<glm::mat4>& out);

// A vertex skinned by `joints` (the skin's matrices, from its first): sum of weight * matrix
// applied to `position`, as skinning.glsl does it.
glm::vec3 skinned_position(const SkinVertex& skin, const glm::mat4* joints, const glm::vec3& position);

// The world-space bounds of every draw's vertices, skinned ones by `joint_matrices` (a Pose's);
// exact (every vertex placed), for the rest pose.
Bounds draw_bounds(const Model& model, const std::vector<glm::mat4>& joint_matrices);

// Grows [lo, hi] over where a skin's vertices can be with `joint_matrices`: each joint's bind-space
// box placed by its matrix. A skinned vertex is a convex combination (weights >= 0 summing to one)
// of its position placed by each of its joints, so it lies inside the union's bounding box.
void extend_by_skin(const Skin& skin, const std::vector<glm::mat4>& joint_matrices, glm::vec3& lo, glm::vec3& hi);

// Grows [lo, hi] over the 8 corners of `box` placed by `m`.
void extend_by_box(const glm::mat4& m, const glm::vec3& box_min, const glm::vec3& box_max, glm::vec3& lo,
                   glm::vec3& hi);

} // namespace scene
