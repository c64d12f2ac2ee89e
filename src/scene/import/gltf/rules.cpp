#include "scene/import/gltf/rules.h"

#include <cmath>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>

#include "scene/import/gltf/accessor.h"

namespace scene::gltf {

namespace {

constexpr int BYTE = TINYGLTF_COMPONENT_TYPE_BYTE;
constexpr int UBYTE = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
constexpr int SHORT = TINYGLTF_COMPONENT_TYPE_SHORT;
constexpr int USHORT = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
constexpr int FLOAT = TINYGLTF_COMPONENT_TYPE_FLOAT;

// Rotations and morph weights in animations: float or any normalized 8/16-bit integer.
const std::initializer_list<ComponentRule> UNIT_RULES{
    {FLOAT, false}, {BYTE, true}, {UBYTE, true}, {SHORT, true}, {USHORT, true}};

// The validator's tolerance for a unit quaternion's length.
constexpr double UNIT_LENGTH_TOLERANCE = 0.00769;

std::string number(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

bool has_index_suffix(std::string_view name, std::string_view prefix) {
    if (!name.starts_with(prefix)) {
        return false;
    }
    std::string_view digits = name.substr(prefix.size());
    return !digits.empty() && digits.find_first_not_of("0123456789") == std::string_view::npos &&
           (digits.size() == 1 || digits[0] != '0');
}

// The semantics the spec defines; application-specific ones start with '_'.
bool is_semantic(const std::string& name) {
    return name == "POSITION" || name == "NORMAL" || name == "TANGENT" || name.starts_with('_') ||
           has_index_suffix(name, "TEXCOORD_") || has_index_suffix(name, "COLOR_") ||
           has_index_suffix(name, "JOINTS_") || has_index_suffix(name, "WEIGHTS_");
}

// Index, image and inverse-bind-matrix data are plain arrays: only vertex data may be strided.
void expect_no_stride(const Context& ctx, const tinygltf::Model& model, int view, const std::string& path,
                      const char* what) {
    if (view >= 0 && model.bufferViews[size_t(view)].byteStride != 0) {
        ctx.fail(path, "bufferView " + std::to_string(view) + " has a byteStride, which " + what + " must not have");
    }
}

size_t morph_target_count(const tinygltf::Model& model, int mesh) {
    return mesh < 0 || model.meshes[size_t(mesh)].primitives.empty()
               ? 0
               : model.meshes[size_t(mesh)].primitives[0].targets.size();
}

// Vertex data is read with memcpy, so packing the spec forbids is still unambiguous: warn only.
void check_vertex_packing(Context& ctx, const tinygltf::Model& model, const tinygltf::Primitive& prim,
                          const std::string& path) {
    std::set<int> unstrided_views;
    for (const auto& [name, accessor] : prim.attributes) {
        const tinygltf::Accessor& acc = model.accessors[size_t(accessor)];
        if (acc.bufferView < 0) {
            continue;
        }
        const tinygltf::BufferView& view = model.bufferViews[size_t(acc.bufferView)];
        uint64_t element = component_size(acc.componentType) * uint64_t(component_count(acc.type));
        if ((view.byteOffset + acc.byteOffset) % 4 != 0 || (view.byteStride == 0 && element % 4 != 0)) {
            ctx.warn(path + ".attributes." + name, "accessor " + std::to_string(accessor) +
                                            " is not aligned to 4 bytes as vertex data must be; read anyway");
        }
        if (view.byteStride == 0 && !unstrided_views.insert(acc.bufferView).second) {
            ctx.warn(path, "two attributes share bufferView " + std::to_string(acc.bufferView) +
                               " without a byteStride; read as tightly packed");
        }
    }
}

void check_targets(const Context& ctx, const tinygltf::Model& model, const tinygltf::Primitive& prim,
                   const std::string& path) {
    for (size_t t = 0; t < prim.targets.size(); ++t) {
        for (const auto& [name, accessor] : prim.targets[t]) {
            std::string target_path = path + "." + item("targets", t) + "." + name;
            auto base = prim.attributes.find(name);
            if (base == prim.attributes.end()) {
                ctx.fail(target_path, "the primitive has no " + name + " attribute to morph");
            }
            size_t count = model.accessors[size_t(accessor)].count;
            size_t base_count = model.accessors[size_t(base->second)].count;
            if (count != base_count) {
                ctx.fail(target_path, "count " + std::to_string(count) + " differs from the attribute's " +
                                          std::to_string(base_count));
            }
        }
    }
}

void check_meshes(Context& ctx, const tinygltf::Model& model) {
    std::set<int> bounded; // POSITION accessors whose min/max were checked
    for (size_t m = 0; m < model.meshes.size(); ++m) {
        const tinygltf::Mesh& mesh = model.meshes[m];
        std::optional<size_t> targets;
        for (size_t p = 0; p < mesh.primitives.size(); ++p) {
            const tinygltf::Primitive& prim = mesh.primitives[p];
            std::string path = item("meshes", m) + "." + item("primitives", p);
            size_t joints = 0;
            size_t weights = 0;
            for (const auto& [name, accessor] : prim.attributes) {
                std::string attr_path = path + ".attributes." + name;
                if (name == "POSITION" && bounded.insert(accessor).second) {
                    check_bounds(ctx, model, accessor, attr_path);
                }
                if (!is_semantic(name)) {
                    ctx.warn(attr_path, "is not a glTF attribute semantic (application-specific ones start "
                                        "with '_'); ignored");
                } else if (name.starts_with("JOINTS_")) {
                    ++joints;
                    expect_format(ctx, model, accessor, attr_path, {TINYGLTF_TYPE_VEC4},
                                  {{UBYTE, false}, {USHORT, false}});
                } else if (name.starts_with("WEIGHTS_")) {
                    ++weights;
                    expect_format(ctx, model, accessor, attr_path, {TINYGLTF_TYPE_VEC4},
                                  {{FLOAT, false}, {UBYTE, true}, {USHORT, true}});
                }
            }
            if (joints != weights) {
                ctx.fail(path + ".attributes", std::to_string(joints) + " JOINTS_n but " + std::to_string(weights) +
                                                   " WEIGHTS_n attributes");
            }
            if (prim.indices >= 0) {
                expect_no_stride(ctx, model, model.accessors[size_t(prim.indices)].bufferView, path + ".indices",
                                 "index data");
            }
            check_targets(ctx, model, prim, path);
            if (targets && *targets != prim.targets.size()) {
                ctx.fail(path + ".targets", std::to_string(prim.targets.size()) + " morph targets, but primitive 0 has " +
                                                std::to_string(*targets) + " (all must have the same number)");
            }
            targets = prim.targets.size();
            check_vertex_packing(ctx, model, prim, path);
        }
        if (!mesh.weights.empty() && mesh.weights.size() != targets.value_or(0)) {
            ctx.fail(item("meshes", m) + ".weights", std::to_string(mesh.weights.size()) + " weights for " +
                                                         std::to_string(targets.value_or(0)) + " morph targets");
        }
    }
}

// Lists every index in `indices` once at most.
void expect_unique(const Context& ctx, const std::vector<int>& indices, const std::string& path) {
    std::set<int> seen;
    for (int i : indices) {
        if (!seen.insert(i).second) {
            ctx.fail(path, "lists node " + std::to_string(i) + " twice");
        }
    }
}

void check_node(Context& ctx, const tinygltf::Model& model, const tinygltf::Node& node, const std::string& path) {
    if (node.rotation.size() == 4) {
        double length = std::sqrt(node.rotation[0] * node.rotation[0] + node.rotation[1] * node.rotation[1] +
                                  node.rotation[2] * node.rotation[2] + node.rotation[3] * node.rotation[3]);
        if (std::abs(length - 1.0) > UNIT_LENGTH_TOLERANCE) {
            ctx.warn(path + ".rotation", "is not a unit quaternion (length " + number(length) + "); normalised");
        }
    }
    if (node.skin >= 0) {
        if (node.mesh < 0) {
            ctx.fail(path + ".skin", "a node with a skin needs a mesh");
        }
        const tinygltf::Mesh& mesh = model.meshes[size_t(node.mesh)];
        for (size_t p = 0; p < mesh.primitives.size(); ++p) {
            const auto& attributes = mesh.primitives[p].attributes;
            if (!attributes.contains("JOINTS_0") || !attributes.contains("WEIGHTS_0")) {
                ctx.fail(path + ".skin", "mesh " + std::to_string(node.mesh) + "'s primitive " + std::to_string(p) +
                                             " has no JOINTS_0 and WEIGHTS_0 for the skin");
            }
        }
    }
    if (!node.weights.empty()) {
        if (node.mesh < 0) {
            ctx.fail(path + ".weights", "a node with weights needs a mesh");
        }
        size_t targets = morph_target_count(model, node.mesh);
        if (node.weights.size() != targets) {
            ctx.fail(path + ".weights", std::to_string(node.weights.size()) + " weights for the " +
                                            std::to_string(targets) + " morph targets of mesh " +
                                            std::to_string(node.mesh));
        }
    }
}

void check_nodes_and_skins(Context& ctx, const tinygltf::Model& model) {
    for (size_t i = 0; i < model.nodes.size(); ++i) {
        check_node(ctx, model, model.nodes[i], item("nodes", i));
    }
    for (size_t s = 0; s < model.scenes.size(); ++s) {
        expect_unique(ctx, model.scenes[s].nodes, item("scenes", s) + ".nodes");
    }
    for (size_t s = 0; s < model.skins.size(); ++s) {
        const tinygltf::Skin& skin = model.skins[s];
        std::string path = item("skins", s);
        if (skin.joints.empty()) {
            ctx.fail(path + ".joints", "must not be empty");
        }
        expect_unique(ctx, skin.joints, path + ".joints");
        if (skin.inverseBindMatrices < 0) {
            continue;
        }
        std::string ibm_path = path + ".inverseBindMatrices";
        expect_format(ctx, model, skin.inverseBindMatrices, ibm_path, {TINYGLTF_TYPE_MAT4}, {{FLOAT, false}});
        const tinygltf::Accessor& ibm = model.accessors[size_t(skin.inverseBindMatrices)];
        if (ibm.count < skin.joints.size()) {
            ctx.fail(ibm_path, "accessor " + std::to_string(skin.inverseBindMatrices) + " has " +
                                   std::to_string(ibm.count) + " matrices for " + std::to_string(skin.joints.size()) +
                                   " joints");
        }
        expect_no_stride(ctx, model, ibm.bufferView, ibm_path, "inverse bind matrices");
    }
}

void check_cameras(const Context& ctx, const tinygltf::Model& model) {
    for (size_t i = 0; i < model.cameras.size(); ++i) {
        const tinygltf::Camera& camera = model.cameras[i];
        std::string path = item("cameras", i) + "." + camera.type;
        // tinygltf reads an absent zfar or aspectRatio as 0; an orthographic zfar is required.
        bool perspective = camera.type == "perspective";
        double znear = perspective ? camera.perspective.znear : camera.orthographic.znear;
        double zfar = perspective ? camera.perspective.zfar : camera.orthographic.zfar;
        if (perspective) {
            const tinygltf::PerspectiveCamera& p = camera.perspective;
            if (!(p.yfov > 0)) {
                ctx.fail(path + ".yfov", number(p.yfov) + " is not greater than 0");
            }
            if (!(p.znear > 0)) {
                ctx.fail(path + ".znear", number(p.znear) + " is not greater than 0");
            }
            if (p.aspectRatio < 0) {
                ctx.fail(path + ".aspectRatio", number(p.aspectRatio) + " is not greater than 0");
            }
        } else {
            if (camera.orthographic.xmag == 0 || camera.orthographic.ymag == 0) {
                ctx.fail(path, "xmag and ymag must not be 0");
            }
            if (znear < 0) {
                ctx.fail(path + ".znear", number(znear) + " is negative");
            }
        }
        if ((zfar != 0 || !perspective) && !(zfar > znear)) {
            ctx.fail(path + ".zfar", number(zfar) + " is not greater than znear " + number(znear));
        }
    }
}

// KHR_lights_punctual: 0 <= innerConeAngle < outerConeAngle <= pi/2 (the spot's smooth edge
// divides by their cosines' difference).
void check_lights(const Context& ctx, const tinygltf::Model& model) {
    for (size_t i = 0; i < model.lights.size(); ++i) {
        const tinygltf::SpotLight& spot = model.lights[i].spot;
        if (model.lights[i].type == "spot" &&
            !(spot.innerConeAngle >= 0 && spot.innerConeAngle < spot.outerConeAngle &&
              spot.outerConeAngle <= std::numbers::pi / 2)) {
            ctx.fail("extensions.KHR_lights_punctual." + item("lights", i) + ".spot",
                     "cone angles " + number(spot.innerConeAngle) + " and " + number(spot.outerConeAngle) +
                         " are not 0 <= innerConeAngle < outerConeAngle <= pi/2");
        }
    }
}

void check_images(const Context& ctx, const tinygltf::Model& model) {
    for (size_t i = 0; i < model.images.size(); ++i) {
        const tinygltf::Image& image = model.images[i];
        if (image.bufferView < 0) {
            continue;
        }
        if (image.mimeType.empty()) {
            ctx.fail(item("images", i), "mimeType is required for an image in a bufferView");
        }
        expect_no_stride(ctx, model, image.bufferView, item("images", i) + ".bufferView", "image data");
    }
}

// One sampler as a channel with `path` uses it; morph_targets counts the weights per keyframe.
void check_sampler(const Context& ctx, const tinygltf::Model& model, const tinygltf::AnimationSampler& sampler,
                   const std::string& path, const std::string& target_path, size_t morph_targets) {
    std::string input_path = path + ".input";
    expect_format(ctx, model, sampler.input, input_path, {TINYGLTF_TYPE_SCALAR}, {{FLOAT, false}});
    std::vector<float> times = read_floats(ctx, model, sampler.input, input_path);
    if (times[0] < 0) {
        ctx.fail(input_path, "time 0 is negative (" + number(times[0]) + ")");
    }
    for (size_t k = 1; k < times.size(); ++k) {
        if (!(times[k] > times[k - 1])) {
            ctx.fail(input_path, "time " + std::to_string(k) + " (" + number(times[k]) + ") is not after time " +
                                     std::to_string(k - 1) + " (" + number(times[k - 1]) + ")");
        }
    }
    bool cubic = sampler.interpolation == "CUBICSPLINE";
    if (cubic && times.size() < 2) {
        ctx.fail(input_path, "CUBICSPLINE needs at least 2 keyframes");
    }
    std::string output_path = path + ".output";
    if (target_path == "rotation") {
        expect_format(ctx, model, sampler.output, output_path, {TINYGLTF_TYPE_VEC4}, UNIT_RULES);
    } else if (target_path == "weights") {
        expect_format(ctx, model, sampler.output, output_path, {TINYGLTF_TYPE_SCALAR}, UNIT_RULES);
    } else {
        expect_format(ctx, model, sampler.output, output_path, {TINYGLTF_TYPE_VEC3}, {{FLOAT, false}});
    }
    size_t per_keyframe = (target_path == "weights" ? morph_targets : 1) * (cubic ? 3 : 1);
    size_t expected = times.size() * per_keyframe;
    size_t count = model.accessors[size_t(sampler.output)].count;
    if (count != expected) {
        ctx.fail(output_path, "accessor " + std::to_string(sampler.output) + " has " + std::to_string(count) +
                                  " elements; " + std::to_string(times.size()) + " keyframes of " + sampler.interpolation +
                                  " " + target_path + " need " + std::to_string(expected));
    }
}

void check_animations(const Context& ctx, const tinygltf::Model& model) {
    for (size_t a = 0; a < model.animations.size(); ++a) {
        const tinygltf::Animation& anim = model.animations[a];
        std::set<std::pair<int, std::string>> animated;
        for (size_t c = 0; c < anim.channels.size(); ++c) {
            const tinygltf::AnimationChannel& channel = anim.channels[c];
            std::string target = item("animations", a) + "." + item("channels", c) + ".target";
            size_t morph_targets = 0;
            if (channel.target_node >= 0) {
                const tinygltf::Node& node = model.nodes[size_t(channel.target_node)];
                std::string what = "node " + std::to_string(channel.target_node) + "'s " + channel.target_path;
                if (!animated.insert({channel.target_node, channel.target_path}).second) {
                    ctx.fail(target, what + " is animated by an earlier channel too");
                }
                if (channel.target_path != "weights" && !node.matrix.empty()) {
                    ctx.fail(target, what + " cannot be animated: the node has a matrix");
                }
                morph_targets = morph_target_count(model, node.mesh);
                if (channel.target_path == "weights" && morph_targets == 0) {
                    ctx.fail(target, what + " cannot be animated: the node has no mesh with morph targets");
                }
            }
            check_sampler(ctx, model, anim.samplers[size_t(channel.sampler)],
                          item("animations", a) + "." + item("samplers", size_t(channel.sampler)),
                          channel.target_path, morph_targets);
        }
    }
}

} // namespace

void check_spec_rules(Context& ctx, const tinygltf::Model& model) {
    check_meshes(ctx, model);
    check_nodes_and_skins(ctx, model);
    check_cameras(ctx, model);
    check_lights(ctx, model);
    check_images(ctx, model);
    check_animations(ctx, model);
}

} // namespace scene::gltf
