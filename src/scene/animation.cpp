// Keyframe sampling and node transforms at a time (the glTF 2.0 spec's "Animations" section and
// its Appendix C, interpolation).
#include "scene/animation.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "base/input_error.h"
#include "scene/eval/skinning.h"

namespace scene {
namespace {

glm::quat quat_at(const float* v) {
    return glm::quat(v[3], v[0], v[1], v[2]); // glTF stores (x, y, z, w); glm's constructor takes w first
}

void store(const glm::quat& q, float* out) {
    out[0] = q.x;
    out[1] = q.y;
    out[2] = q.z;
    out[3] = q.w;
}

void normalise_quat(float* v) {
    glm::quat q = quat_at(v);
    float length = glm::length(q);
    store(length > 0.0f ? q / length : glm::quat(1.0f, 0.0f, 0.0f, 0.0f), v);
}

// Spherical interpolation from a to b by s along the shorter arc, normalised.
glm::quat shortest_slerp(glm::quat a, glm::quat b, float s) {
    float cos_angle = glm::dot(a, b);
    if (cos_angle < 0.0f) {
        b = -b; // q and -q are the same rotation; the negated one is the nearer
        cos_angle = -cos_angle;
    }
    glm::quat q;
    if (cos_angle > 0.9995f) {
        q = a * (1.0f - s) + b * s; // nearly equal: slerp's sine ratio loses precision, lerp does not
    } else {
        float angle = std::acos(cos_angle);
        float sin_angle = std::sin(angle);
        q = a * (std::sin((1.0f - s) * angle) / sin_angle) + b * (std::sin(s * angle) / sin_angle);
    }
    return glm::normalize(q);
}

} // namespace

void sample(const AnimationSampler& sampler, float t, bool rotation, float* out) {
    const std::vector<float>& times = sampler.times;
    const size_t n = sampler.components;
    const bool cubic = sampler.interpolation == Interpolation::CubicSpline;
    // Where key k's value starts: CUBICSPLINE keeps (in-tangent, value, out-tangent) triples.
    auto value = [&](size_t k) { return sampler.values.data() + (cubic ? (3 * k + 1) * n : k * n); };
    const size_t last = times.size() - 1;
    // The first key after t; keys at or before t end the segment's start.
    size_t next = size_t(std::upper_bound(times.begin(), times.end(), t) - times.begin());
    if (next == 0 || next > last || sampler.interpolation == Interpolation::Step) {
        size_t k = next == 0 ? 0 : next - 1;
        std::copy_n(value(k), n, out);
        if (rotation)
            normalise_quat(out);
        return;
    }
    const size_t k = next - 1;
    const float interval = times[next] - times[k];
    const float s = (t - times[k]) / interval;
    if (sampler.interpolation == Interpolation::Linear) {
        if (rotation) {
            store(shortest_slerp(quat_at(value(k)), quat_at(value(next)), s), out);
            return;
        }
        for (size_t c = 0; c < n; ++c)
            out[c] = value(k)[c] + (value(next)[c] - value(k)[c]) * s;
        return;
    }
    // Cubic Hermite spline; the tangents are per second, so they scale by the key interval.
    const float s2 = s * s;
    const float s3 = s2 * s;
    const float h00 = 2 * s3 - 3 * s2 + 1;
    const float h10 = s3 - 2 * s2 + s;
    const float h01 = -2 * s3 + 3 * s2;
    const float h11 = s3 - s2;
    const float* out_tangent = value(k) + n;
    const float* in_tangent = value(next) - n;
    for (size_t c = 0; c < n; ++c) {
        out[c] = h00 * value(k)[c] + h10 * interval * out_tangent[c] + h01 * value(next)[c] +
                 h11 * interval * in_tangent[c];
    }
    if (rotation)
        normalise_quat(out);
}

glm::mat4 local_matrix(const NodeRest& node) {
    if (node.has_matrix)
        return node.matrix;
    float length = glm::length(node.rotation);
    glm::mat4 r = length > 0.0f ? glm::mat4_cast(node.rotation / length) : glm::mat4(1.0f);
    return glm::translate(glm::mat4(1.0f), node.translation) * r * glm::scale(glm::mat4(1.0f), node.scale);
}

std::vector<uint32_t> select_animations(const Rig& rig, const std::string& choice) {
    const size_t count = rig.animations.size();
    if (choice.empty())
        return count > 0 ? std::vector<uint32_t>{0} : std::vector<uint32_t>{};
    if (choice == "none")
        return {};
    std::vector<uint32_t> all;
    for (uint32_t i = 0; i < count; ++i)
        all.push_back(i);
    if (choice == "all")
        return all;
    uint32_t index = 0;
    auto [end, error] = std::from_chars(choice.data(), choice.data() + choice.size(), index);
    if (error == std::errc() && end == choice.data() + choice.size()) {
        if (index >= count)
            throw base::InputError("--animation: index " + choice + " is out of range (the model has " +
                                   std::to_string(count) + " animation" + (count == 1 ? "" : "s") + ")");
        return {index};
    }
    std::string names;
    for (uint32_t i = 0; i < count; ++i) {
        if (rig.animations[i].name == choice)
            return {i};
        names += (i == 0 ? "'" : ", '") + rig.animations[i].name + "'";
    }
    throw base::InputError("--animation: no animation named '" + choice + "' (the model has " +
                           (count == 0 ? std::string("none") : names) + ")");
}

std::vector<uint32_t> step_selection(const Rig& rig, const std::vector<uint32_t>& current, int steps) {
    const int count = int(rig.animations.size());
    if (count == 0)
        return {};
    const int positions = count + (count > 1 ? 2 : 1); // the animations, "all" when it differs, "none"
    const int none = positions - 1;
    int position = current.empty() ? none : current.size() > 1 ? count : int(current[0]);
    position = ((position + steps) % positions + positions) % positions;
    if (position == none)
        return {};
    return position == count ? select_animations(rig, "all") : std::vector<uint32_t>{uint32_t(position)};
}

std::string selection_name(const Rig& rig, const std::vector<uint32_t>& selected) {
    if (selected.empty())
        return "no animation";
    return selected.size() > 1 ? "all animations" : rig.animations[selected[0]].name;
}

float clip_time(double seconds, float duration) {
    if (!(duration > 0.0f))
        return 0.0f;
    double t = std::fmod(seconds, double(duration));
    return float(t < 0.0 ? t + double(duration) : t);
}

void evaluate_pose(const Rig& rig, const std::vector<uint32_t>& selected, double seconds, Pose& pose) {
    // Local transforms start at rest; the channels overwrite what they animate.
    std::vector<NodeRest>& local = pose.local;
    local.assign(rig.nodes.begin(), rig.nodes.end());
    pose.weights.assign(rig.rest_weights.begin(), rig.rest_weights.end());
    for (uint32_t a : selected) {
        const Animation& animation = rig.animations[a];
        const float t = clip_time(seconds, animation.duration);
        for (const AnimationChannel& channel : animation.channels) {
            NodeRest& node = local[channel.node];
            const AnimationSampler& sampler = animation.samplers[channel.sampler];
            float value[4];
            switch (channel.path) {
            case AnimatedPath::Translation:
                sample(sampler, t, false, value);
                node.translation = glm::vec3(value[0], value[1], value[2]);
                break;
            case AnimatedPath::Rotation:
                sample(sampler, t, true, value);
                node.rotation = quat_at(value);
                break;
            case AnimatedPath::Scale:
                sample(sampler, t, false, value);
                node.scale = glm::vec3(value[0], value[1], value[2]);
                break;
            case AnimatedPath::Weights:
                // import/gltf/rules.cpp matched the sampler's values per key to the node's target count.
                sample(sampler, t, false, pose.weights.data() + node.weights_offset);
                break;
            }
        }
    }
    pose.node_world.resize(rig.nodes.size());
    for (uint32_t index : rig.parents_first) {
        const int32_t parent = rig.nodes[index].parent;
        const glm::mat4 m = local_matrix(local[index]);
        pose.node_world[index] = parent >= 0 ? pose.node_world[size_t(parent)] * m : m;
    }
    joint_matrices(rig, pose.node_world, pose.joint_matrices);
}

} // namespace scene
