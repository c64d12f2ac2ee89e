#include "scene/import/gltf/animation.h"

#include <algorithm>

#include "scene/import/gltf/accessor.h"

namespace scene::gltf {

namespace {

AnimatedPath animated_path(const std::string& path) {
    return path == "translation" ? AnimatedPath::Translation
           : path == "rotation"  ? AnimatedPath::Rotation
           : path == "scale"     ? AnimatedPath::Scale
                                 : AnimatedPath::Weights; // the schema pass allows no other
}

Interpolation interpolation(const std::string& name) {
    return name == "STEP" ? Interpolation::Step : name == "CUBICSPLINE" ? Interpolation::CubicSpline : Interpolation::Linear;
}

} // namespace

void build_animations(const Context& ctx, const tinygltf::Model& model, Model& out) {
    for (size_t a = 0; a < model.animations.size(); ++a) {
        const tinygltf::Animation& source = model.animations[a];
        const std::string path = item("animations", a);
        Animation animation;
        animation.name = source.name.empty() ? "animation " + std::to_string(a) : source.name;
        for (size_t s = 0; s < source.samplers.size(); ++s) {
            const tinygltf::AnimationSampler& sampler = source.samplers[s];
            const std::string sampler_path = path + "." + item("samplers", s);
            AnimationSampler out_sampler;
            out_sampler.times = read_floats(ctx, model, sampler.input, sampler_path + ".input");
            out_sampler.values = read_floats(ctx, model, sampler.output, sampler_path + ".output");
            out_sampler.interpolation = interpolation(sampler.interpolation);
            animation.samplers.push_back(std::move(out_sampler));
        }
        for (const tinygltf::AnimationChannel& channel : source.channels) {
            if (channel.target_node < 0) {
                continue;
            }
            AnimationChannel out_channel{uint32_t(channel.target_node), animated_path(channel.target_path),
                                         uint32_t(channel.sampler)};
            AnimationSampler& sampler = animation.samplers[out_channel.sampler];
            // Elements per key: rules.cpp matched the output count to the keys for this path.
            size_t keys = sampler.times.size() * (sampler.interpolation == Interpolation::CubicSpline ? 3 : 1);
            sampler.components = uint32_t(sampler.values.size() / keys);
            animation.duration = std::max(animation.duration, sampler.times.back());
            animation.channels.push_back(out_channel);
        }
        out.rig.animations.push_back(std::move(animation));
    }
}

} // namespace scene::gltf
