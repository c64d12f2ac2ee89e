// glTF animation as plain data (the loader fills it) and its evaluation at a time: the node
// hierarchy's rest transforms, keyframe samplers, channels, and the per-frame Pose they give.
// Pure CPU, no Vulkan: the renderer reads a Pose and nothing else of this file.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace scene {

enum class Interpolation { Step, Linear, CubicSpline };
enum class AnimatedPath { Translation, Rotation, Scale, Weights };

// One glTF sampler: key times (strictly increasing, checked by the loader) and the output values,
// `components` floats per element; CUBICSPLINE stores (in-tangent, value, out-tangent) per key.
struct AnimationSampler {
    std::vector<float> times;
    std::vector<float> values;
    uint32_t components = 3; // 3 translation/scale, 4 rotation (x, y, z, w), morph target count for weights
    Interpolation interpolation = Interpolation::Linear;
};

struct AnimationChannel {
    uint32_t node = 0;
    AnimatedPath path = AnimatedPath::Translation;
    uint32_t sampler = 0;
};

struct Animation {
    std::string name; // glTF name, else "animation N"
    std::vector<AnimationSampler> samplers;
    std::vector<AnimationChannel> channels; // only those with a target node (the spec allows none)
    float duration = 0.0f; // the last key time over the channels' samplers
};

// A node's rest transform: TRS, or a matrix (which the spec forbids animating).
struct NodeRest {
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
    bool has_matrix = false;
    glm::mat4 matrix{1.0f};
    int32_t parent = -1;
    // The node's morph weights: Rig::rest_weights and Pose::weights [weights_offset, + weight_count)
    // (the morph target count of its mesh; 0 for other nodes).
    uint32_t weights_offset = 0;
    uint32_t weight_count = 0;
};

// Bounds of the bind-space vertices a joint moves (weight above zero); `used` false: none.
struct JointBounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    bool used = false;
};

// A glTF skin (the spec's "Skins"): the skinned vertices are drawn in the space the joints give,
// each joint's matrix being world(joint) * inverse_bind[j]; the skinned node's own transform is
// ignored, as the spec says. scene/skinning.h computes the matrices.
struct Skin {
    std::string name;                     // glTF name, else "skin N"
    std::vector<uint32_t> joints;         // node indices
    std::vector<glm::mat4> inverse_bind;  // one per joint; identity when the file has none
    uint32_t first_matrix = 0;            // where its joints start in Pose::joint_matrices
    std::vector<JointBounds> joint_bounds; // per joint, over the vertices drawn with this skin
};

// What animates a model: every node's rest transform in an order where parents come before their
// children, and the animations. Empty for OBJ models and glTF files without animations.
struct Rig {
    std::vector<NodeRest> nodes;
    std::vector<uint32_t> parents_first; // node indices, each after its parent
    std::vector<Animation> animations;
    std::vector<Skin> skins;
    // Every morphed node's weights at rest: node.weights, else its mesh's weights, else zeros.
    std::vector<float> rest_weights;
    uint32_t joint_matrix_count = 0; // all skins' joints together
};

// The animated state of one frame, consumed by the renderer in one place: the world matrix of
// every node (indexed like Rig::nodes and scene::Draw::node).
struct Pose {
    std::vector<glm::mat4> node_world;
    std::vector<float> weights; // morph weights, laid out like Rig::rest_weights
    std::vector<glm::mat4> joint_matrices; // every skin's, at Skin::first_matrix (scene/skinning.h)
    std::vector<NodeRest> local; // scratch: this frame's local transforms, kept for its allocation
};

// A sampler's value at time t (seconds in the sampler's own clock): before the first key and
// after the last the end values hold. Writes `components` floats to `out`. Rotations come back
// normalised (LINEAR by shortest-path slerp; STEP and CUBICSPLINE values normalised).
void sample(const AnimationSampler& sampler, float t, bool rotation, float* out);

// The local matrix of a rest transform (T * R * S, or the matrix).
glm::mat4 local_matrix(const NodeRest& node);

// Evaluates the chosen animations at `seconds` on the scene clock, each looping over its own
// duration (negative times loop backwards from the end), and writes every node's world matrix
// and every skin's joint matrices.
// `pose` keeps its allocation between calls. Later animations in `selected` win where two
// animate the same property.
void evaluate_pose(const Rig& rig, const std::vector<uint32_t>& selected, double seconds, Pose& pose);

// Which animations `--animation` names: "" (the default) the first one if any, "none", "all",
// an index or a name. Throws base::InputError naming the option and what the model has.
std::vector<uint32_t> select_animations(const Rig& rig, const std::string& choice);

// The viewer's `[` / `]`: the choice `steps` places on from `current` in the cycle
// animation 0, 1, ..., N-1, all (when N > 1), none, and round again.
std::vector<uint32_t> step_selection(const Rig& rig, const std::vector<uint32_t>& current, int steps);
// A choice in words: the animation's name, "all animations" or "no animation".
std::string selection_name(const Rig& rig, const std::vector<uint32_t>& selected);

// The pose of the chosen animations at any time, for one model; reuses its allocation.
class Animator {
public:
    Animator(const Rig& rig, std::vector<uint32_t> selected) : rig_(rig), selected_(std::move(selected)) {}

    // The pose at `seconds`; null for a model without animations (its draws keep the rest pose
    // the loader placed them in, at no cost). With none selected it is the rest pose.
    const Pose* at(double seconds) {
        if (rig_.animations.empty())
            return nullptr;
        evaluate_pose(rig_, selected_, seconds, pose_);
        return &pose_;
    }
    const std::vector<uint32_t>& selected() const { return selected_; }
    void select(std::vector<uint32_t> selected) { selected_ = std::move(selected); }

private:
    const Rig& rig_;
    std::vector<uint32_t> selected_;
    Pose pose_;
};

// The time inside a clip of `duration` seconds that scene time `seconds` maps to (looping).
float clip_time(double seconds, float duration);

} // namespace scene
