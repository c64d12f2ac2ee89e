#include "scene/import/gltf/schema.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

#include "scene/import/gltf/meshopt.h"
#include "scene/json_place.h"

namespace scene::gltf {

namespace {

using nlohmann::json;

// "a.b" JSON paths; top-level properties have an empty parent.
std::string join(const std::string& parent, const std::string& key) {
    return parent.empty() ? key : parent + "." + key;
}

constexpr double MAX_EXACT_INTEGER = 9007199254740992.0; // 2^53: larger doubles skip integers

// Walks the document; every check names the JSON path of what it rejects.
class Checker {
public:
    Checker(const Context& ctx, const json& doc) : ctx_(ctx), doc_(doc) {
        if (const json* ext = doc.contains("extensions") ? &doc["extensions"] : nullptr) {
            if (ext->is_object() && ext->contains("KHR_lights_punctual")) {
                const json& lights = (*ext)["KHR_lights_punctual"];
                if (lights.is_object() && lights.contains("lights") && lights["lights"].is_array()) {
                    light_count_ = lights["lights"].size();
                }
            }
        }
    }

    size_t count(const char* array) const {
        auto it = doc_.find(array);
        return it != doc_.end() && it->is_array() ? it->size() : 0;
    }
    size_t light_count() const { return light_count_; }

    [[noreturn]] void fail(const std::string& path, const std::string& problem) const {
        ctx_.fail(path, problem);
    }

    const json* find(const json& obj, const char* key) const {
        auto it = obj.find(key);
        return it == obj.end() ? nullptr : &*it;
    }
    void require(const json& obj, const char* key, const std::string& path) const {
        if (!obj.contains(key)) {
            fail(path, "required property '" + std::string(key) + "' is missing");
        }
    }

    const json* object(const json& obj, const char* key, const std::string& path,
                       bool required = false) const {
        return typed(obj, key, path, required, &json::is_object, "an object");
    }
    const json* array(const json& obj, const char* key, const std::string& path,
                      bool required = false) const {
        return typed(obj, key, path, required, &json::is_array, "an array");
    }
    const json* string(const json& obj, const char* key, const std::string& path,
                       bool required = false) const {
        return typed(obj, key, path, required, &json::is_string, "a string");
    }
    void boolean(const json& obj, const char* key, const std::string& path) const {
        typed(obj, key, path, false, &json::is_boolean, "a boolean");
    }
    void number(const json& obj, const char* key, const std::string& path, bool required = false) const {
        typed(obj, key, path, required, &json::is_number, "a number");
    }
    void numbers(const json& obj, const char* key, const std::string& path, size_t size) const {
        const json* a = array(obj, key, path);
        if (a == nullptr) {
            return;
        }
        std::string p = join(path, key);
        if (size != 0 && a->size() != size) {
            fail(p, "expected " + std::to_string(size) + " numbers, got " + std::to_string(a->size()));
        }
        for (const json& v : *a) {
            if (!v.is_number()) {
                fail(p, "expected an array of numbers");
            }
        }
    }

    // A non-negative integer; nullopt when absent and not required.
    std::optional<uint64_t> uint(const json& obj, const char* key, const std::string& path,
                                 bool required = false) const {
        const json* v = find(obj, key);
        if (v == nullptr) {
            if (required) {
                require(obj, key, path);
            }
            return std::nullopt;
        }
        return as_uint(*v, join(path, key));
    }

    uint64_t as_uint(const json& v, const std::string& path) const {
        if (v.is_number_unsigned()) {
            return v.get<uint64_t>();
        }
        if (v.is_number_float()) {
            double d = v.get<double>();
            if (d >= 0.0 && d <= MAX_EXACT_INTEGER && std::floor(d) == d) {
                return uint64_t(d);
            }
        }
        fail(path, "expected a non-negative integer, got " + v.dump());
    }

    void index(const json& obj, const char* key, const std::string& path, size_t target_count,
               const char* target, bool required = false) const {
        if (std::optional<uint64_t> i = uint(obj, key, path, required)) {
            check_index(*i, join(path, key), target_count, target);
        }
    }
    void check_index(uint64_t i, const std::string& path, size_t target_count, const char* target) const {
        if (i >= target_count) {
            fail(path, "index " + std::to_string(i) + " out of range (" + std::to_string(target_count) + " " +
                           target + ")");
        }
    }

    // Calls visit(element, path) for each element of a top-level array, each required to be an object.
    template <class Visit> void each(const char* array_name, Visit visit) const {
        const json* a = array(doc_, array_name, "");
        if (a == nullptr) {
            return;
        }
        for (size_t i = 0; i < a->size(); ++i) {
            std::string path = item(array_name, i);
            if (!(*a)[i].is_object()) {
                fail(path, type_mismatch("an object", (*a)[i]));
            }
            visit((*a)[i], path);
        }
    }

    void texture_info(const json& obj, const char* key, const std::string& parent) const {
        const json* info = object(obj, key, parent);
        if (info == nullptr) {
            return;
        }
        std::string path = parent + "." + key;
        index(*info, "index", path, count("textures"), "textures", true);
        uint(*info, "texCoord", path);
        number(*info, "scale", path);
        number(*info, "strength", path);
        if (const json* ext = object(*info, "extensions", path)) {
            std::string ext_path = path + ".extensions";
            if (const json* tt = object(*ext, "KHR_texture_transform", ext_path)) {
                std::string tt_path = ext_path + ".KHR_texture_transform";
                numbers(*tt, "offset", tt_path, 2);
                number(*tt, "rotation", tt_path);
                numbers(*tt, "scale", tt_path, 2);
                uint(*tt, "texCoord", tt_path);
            }
        }
    }

private:
    const json* typed(const json& obj, const char* key, const std::string& path, bool required,
                      bool (json::*is)() const noexcept, const char* what) const {
        const json* v = find(obj, key);
        if (v == nullptr) {
            if (required) {
                require(obj, key, path);
            }
            return nullptr;
        }
        if (!(v->*is)()) {
            fail(join(path, key), type_mismatch(what, *v));
        }
        return v;
    }

    const Context& ctx_;
    const json& doc_;
    size_t light_count_ = 0;
};

void check_asset_and_extensions(const Checker& c, const json& doc) {
    for (const char* key : {"extensionsUsed", "extensionsRequired"}) {
        if (const json* list = c.array(doc, key, "")) {
            for (const json& name : *list) {
                if (!name.is_string()) {
                    c.fail(key, "expected an array of strings");
                }
            }
        }
    }
    if (const json* required = c.find(doc, "extensionsRequired")) {
        for (const json& name : *required) {
            if (!is_supported_extension(name.get<std::string>())) {
                c.fail("extensionsRequired", "unsupported extension " + name.get<std::string>());
            }
        }
    }
    const json* asset = c.object(doc, "asset", "", true);
    const json* version = c.string(*asset, "version", "asset", true);
    const std::string& v = version->get_ref<const std::string&>();
    size_t dot = v.find('.');
    auto digits = [](std::string_view s) {
        return !s.empty() && s.find_first_not_of("0123456789") == std::string_view::npos;
    };
    if (dot == std::string::npos || !digits(std::string_view(v).substr(0, dot)) ||
        !digits(std::string_view(v).substr(dot + 1))) {
        c.fail("asset.version", "'" + v + "' is not of the form MAJOR.MINOR");
    }
    if (v.substr(0, dot) != "2") {
        c.fail("asset.version", "glTF " + v + " is not supported (only 2.x)");
    }
    // minVersion is the oldest glTF the file needs: this loader implements 2.0.
    if (const json* min_version = c.string(*asset, "minVersion", "asset")) {
        const std::string& m = min_version->get_ref<const std::string&>();
        if (m != "2.0") {
            c.fail("asset.minVersion", "'" + m + "' is not 2.0 (this loader implements glTF 2.0)");
        }
    }
}

void check_scenes_and_nodes(const Checker& c, const json& doc, const DocumentSource& source) {
    c.index(doc, "scene", "", c.count("scenes"), "scenes");
    c.each("scenes", [&](const json& scene, const std::string& path) {
        c.string(scene, "name", path);
        if (const json* nodes = c.array(scene, "nodes", path)) {
            for (size_t i = 0; i < nodes->size(); ++i) {
                c.check_index(c.as_uint((*nodes)[i], path + ".nodes"), path + ".nodes", c.count("nodes"),
                              "nodes");
            }
        }
    });
    if (c.count("nodes") > source.max_nodes) {
        c.fail("nodes", std::to_string(c.count("nodes")) + " nodes, over the limit of " +
                            std::to_string(source.max_nodes));
    }
    c.each("nodes", [&](const json& node, const std::string& path) {
        c.string(node, "name", path);
        if (const json* children = c.array(node, "children", path)) {
            for (const json& child : *children) {
                c.check_index(c.as_uint(child, path + ".children"), path + ".children", c.count("nodes"),
                              "nodes");
            }
        }
        c.index(node, "mesh", path, c.count("meshes"), "meshes");
        c.index(node, "camera", path, c.count("cameras"), "cameras");
        c.index(node, "skin", path, c.count("skins"), "skins");
        c.numbers(node, "matrix", path, 16);
        c.numbers(node, "translation", path, 3);
        c.numbers(node, "rotation", path, 4);
        c.numbers(node, "scale", path, 3);
        c.numbers(node, "weights", path, 0);
        // tinygltf keeps only the matrix of a node that has both, so this is checked here.
        if (node.contains("matrix") &&
            (node.contains("translation") || node.contains("rotation") || node.contains("scale"))) {
            c.fail(path, "has both a matrix and translation/rotation/scale (only one or the other)");
        }
        if (const json* ext = c.object(node, "extensions", path)) {
            if (const json* light = c.object(*ext, "KHR_lights_punctual", path + ".extensions")) {
                c.index(*light, "light", path + ".extensions.KHR_lights_punctual", c.light_count(), "lights",
                        true);
            }
        }
    });
    c.each("skins", [&](const json& skin, const std::string& path) {
        c.index(skin, "inverseBindMatrices", path, c.count("accessors"), "accessors");
        c.index(skin, "skeleton", path, c.count("nodes"), "nodes");
        if (const json* joints = c.array(skin, "joints", path, true)) {
            for (const json& joint : *joints) {
                c.check_index(c.as_uint(joint, path + ".joints"), path + ".joints", c.count("nodes"),
                              "nodes");
            }
        }
    });
}

// The shape of KHR_draco_mesh_compression; what the ids and counts mean is checked when the data
// is decoded (draco.cpp).
void check_draco_extension(const Checker& c, const json& prim, const std::string& prim_path) {
    const json* ext = c.object(prim, "extensions", prim_path);
    const json* draco =
        ext != nullptr ? c.object(*ext, "KHR_draco_mesh_compression", prim_path + ".extensions") : nullptr;
    if (draco == nullptr) {
        return;
    }
    std::string path = prim_path + ".extensions.KHR_draco_mesh_compression";
    c.index(*draco, "bufferView", path, c.count("bufferViews"), "bufferViews", true);
    for (const auto& [name, id] : c.object(*draco, "attributes", path, true)->items()) {
        c.as_uint(id, path + ".attributes." + name);
    }
}

void check_meshes(const Checker& c) {
    c.each("meshes", [&](const json& mesh, const std::string& path) {
        c.string(mesh, "name", path);
        const json* primitives = c.array(mesh, "primitives", path, true);
        if (primitives->empty()) {
            c.fail(path + ".primitives", "must not be empty");
        }
        for (size_t p = 0; p < primitives->size(); ++p) {
            const json& prim = (*primitives)[p];
            std::string prim_path = path + "." + item("primitives", p);
            if (!prim.is_object()) {
                c.fail(prim_path, type_mismatch("an object", prim));
            }
            const json* attributes = c.object(prim, "attributes", prim_path, true);
            for (const auto& [name, accessor] : attributes->items()) {
                c.check_index(c.as_uint(accessor, prim_path + ".attributes." + name),
                              prim_path + ".attributes." + name, c.count("accessors"), "accessors");
            }
            c.index(prim, "indices", prim_path, c.count("accessors"), "accessors");
            c.index(prim, "material", prim_path, c.count("materials"), "materials");
            if (std::optional<uint64_t> mode = c.uint(prim, "mode", prim_path); mode && *mode > 6) {
                c.fail(prim_path + ".mode",
                       "mode " + std::to_string(*mode) + " is not a glTF primitive mode (0..6)");
            }
            check_draco_extension(c, prim, prim_path);
            if (const json* targets = c.array(prim, "targets", prim_path)) {
                for (const json& target : *targets) {
                    if (!target.is_object()) {
                        c.fail(prim_path + ".targets", "expected an array of objects");
                    }
                    for (const auto& [name, accessor] : target.items()) {
                        c.check_index(c.as_uint(accessor, prim_path + ".targets"), prim_path + ".targets",
                                      c.count("accessors"), "accessors");
                    }
                }
            }
        }
    });
}

void check_accessors(const Checker& c) {
    static constexpr std::array<uint64_t, 6> component_types{5120, 5121, 5122, 5123, 5125, 5126};
    static constexpr std::array<std::string_view, 7> types{"SCALAR", "VEC2", "VEC3", "VEC4",
                                                           "MAT2",   "MAT3", "MAT4"};
    c.each("accessors", [&](const json& acc, const std::string& path) {
        c.index(acc, "bufferView", path, c.count("bufferViews"), "bufferViews");
        if (c.uint(acc, "byteOffset", path) && !acc.contains("bufferView")) {
            c.fail(path + ".byteOffset", "is set but bufferView is not");
        }
        uint64_t component = *c.uint(acc, "componentType", path, true);
        if (std::find(component_types.begin(), component_types.end(), component) == component_types.end()) {
            c.fail(path + ".componentType", std::to_string(component) + " is not a glTF component type");
        }
        c.boolean(acc, "normalized", path);
        const uint64_t count = *c.uint(acc, "count", path, true);
        if (count == 0) {
            c.fail(path + ".count", "must be at least 1");
        }
        const std::string& type = c.string(acc, "type", path, true)->get_ref<const std::string&>();
        if (std::find(types.begin(), types.end(), type) == types.end()) {
            c.fail(path + ".type", "'" + type + "' is not a glTF accessor type");
        }
        c.numbers(acc, "min", path, 0);
        c.numbers(acc, "max", path, 0);
        if (const json* sparse = c.object(acc, "sparse", path)) {
            std::string sp = path + ".sparse";
            // Checked here, on the number as written: tinygltf keeps it in an int.
            const uint64_t sparse_count = *c.uint(*sparse, "count", sp, true);
            if (sparse_count == 0) {
                c.fail(sp + ".count", "must be at least 1");
            }
            if (sparse_count > count) {
                c.fail(sp + ".count", std::to_string(sparse_count) + " is not in 1..count");
            }
            const json* indices = c.object(*sparse, "indices", sp, true);
            c.index(*indices, "bufferView", sp + ".indices", c.count("bufferViews"), "bufferViews", true);
            c.uint(*indices, "byteOffset", sp + ".indices");
            uint64_t index_type = *c.uint(*indices, "componentType", sp + ".indices", true);
            if (index_type != 5121 && index_type != 5123 && index_type != 5125) {
                c.fail(sp + ".indices.componentType",
                       std::to_string(index_type) + " is not an unsigned integer type");
            }
            const json* values = c.object(*sparse, "values", sp, true);
            c.index(*values, "bufferView", sp + ".values", c.count("bufferViews"), "bufferViews", true);
            c.uint(*values, "byteOffset", sp + ".values");
        }
    });
}

// Types, indices and enums of animations; what the samplers' data must be is rules.cpp's part.
void check_animations(const Checker& c) {
    c.each("animations", [&](const json& anim, const std::string& path) {
        c.string(anim, "name", path);
        const json* samplers = c.array(anim, "samplers", path, true);
        if (samplers->empty()) {
            c.fail(path + ".samplers", "must not be empty");
        }
        for (size_t s = 0; s < samplers->size(); ++s) {
            const json& sampler = (*samplers)[s];
            std::string sp = path + "." + item("samplers", s);
            if (!sampler.is_object()) {
                c.fail(sp, type_mismatch("an object", sampler));
            }
            c.index(sampler, "input", sp, c.count("accessors"), "accessors", true);
            c.index(sampler, "output", sp, c.count("accessors"), "accessors", true);
            if (const json* interpolation = c.string(sampler, "interpolation", sp)) {
                const std::string& i = interpolation->get_ref<const std::string&>();
                if (i != "LINEAR" && i != "STEP" && i != "CUBICSPLINE") {
                    c.fail(sp + ".interpolation", "'" + i + "' is not LINEAR, STEP or CUBICSPLINE");
                }
            }
        }
        const json* channels = c.array(anim, "channels", path, true);
        if (channels->empty()) {
            c.fail(path + ".channels", "must not be empty");
        }
        for (size_t i = 0; i < channels->size(); ++i) {
            const json& channel = (*channels)[i];
            std::string cp = path + "." + item("channels", i);
            if (!channel.is_object()) {
                c.fail(cp, type_mismatch("an object", channel));
            }
            c.index(channel, "sampler", cp, samplers->size(), "samplers", true);
            const json* target = c.object(channel, "target", cp, true);
            std::string tp = cp + ".target";
            c.index(*target, "node", tp, c.count("nodes"), "nodes");
            const std::string& p = c.string(*target, "path", tp, true)->get_ref<const std::string&>();
            if (p != "translation" && p != "rotation" && p != "scale" && p != "weights") {
                c.fail(tp + ".path", "'" + p + "' is not translation, rotation, scale or weights");
            }
        }
    });
}

void check_materials(const Checker& c) {
    c.each("materials", [&](const json& mat, const std::string& path) {
        c.string(mat, "name", path);
        if (const json* pbr = c.object(mat, "pbrMetallicRoughness", path)) {
            std::string p = path + ".pbrMetallicRoughness";
            c.numbers(*pbr, "baseColorFactor", p, 4);
            c.texture_info(*pbr, "baseColorTexture", p);
            c.number(*pbr, "metallicFactor", p);
            c.number(*pbr, "roughnessFactor", p);
            c.texture_info(*pbr, "metallicRoughnessTexture", p);
        }
        for (const char* key : {"normalTexture", "occlusionTexture", "emissiveTexture"}) {
            c.texture_info(mat, key, path);
        }
        c.numbers(mat, "emissiveFactor", path, 3);
        if (const json* mode = c.string(mat, "alphaMode", path)) {
            const std::string& m = mode->get_ref<const std::string&>();
            if (m != "OPAQUE" && m != "MASK" && m != "BLEND") {
                c.fail(path + ".alphaMode", "'" + m + "' is not OPAQUE, MASK or BLEND");
            }
        }
        c.number(mat, "alphaCutoff", path);
        c.boolean(mat, "doubleSided", path);
        const json* ext = c.object(mat, "extensions", path);
        if (ext == nullptr) {
            return;
        }
        std::string ep = path + ".extensions";
        if (const json* sg = c.object(*ext, "KHR_materials_pbrSpecularGlossiness", ep)) {
            std::string p = ep + ".KHR_materials_pbrSpecularGlossiness";
            c.numbers(*sg, "diffuseFactor", p, 4);
            c.texture_info(*sg, "diffuseTexture", p);
            c.numbers(*sg, "specularFactor", p, 3);
            c.number(*sg, "glossinessFactor", p);
            c.texture_info(*sg, "specularGlossinessTexture", p);
        }
        if (const json* spec = c.object(*ext, "KHR_materials_specular", ep)) {
            std::string p = ep + ".KHR_materials_specular";
            c.number(*spec, "specularFactor", p);
            c.texture_info(*spec, "specularTexture", p);
            c.numbers(*spec, "specularColorFactor", p, 3);
            c.texture_info(*spec, "specularColorTexture", p);
        }
        if (const json* strength = c.object(*ext, "KHR_materials_emissive_strength", ep)) {
            c.number(*strength, "emissiveStrength", ep + ".KHR_materials_emissive_strength");
        }
        if (const json* ior = c.object(*ext, "KHR_materials_ior", ep)) {
            c.number(*ior, "ior", ep + ".KHR_materials_ior");
        }
    });
    c.each("textures", [&](const json& tex, const std::string& path) {
        c.index(tex, "sampler", path, c.count("samplers"), "samplers");
        c.index(tex, "source", path, c.count("images"), "images");
        if (const json* ext = c.object(tex, "extensions", path)) {
            for (const char* name : {"EXT_texture_webp", "KHR_texture_basisu"}) {
                if (const json* image = c.object(*ext, name, path + ".extensions")) {
                    c.index(*image, "source", path + ".extensions." + name, c.count("images"), "images");
                }
            }
        }
    });
    c.each("samplers", [&](const json& sampler, const std::string& path) {
        for (const char* key : {"magFilter", "minFilter", "wrapS", "wrapT"}) {
            c.uint(sampler, key, path);
        }
    });
}

void check_cameras_and_lights(const Checker& c, const json& doc) {
    c.each("cameras", [&](const json& camera, const std::string& path) {
        const std::string& type = c.string(camera, "type", path, true)->get_ref<const std::string&>();
        if (type != "perspective" && type != "orthographic") {
            c.fail(path + ".type", "'" + type + "' is not perspective or orthographic");
        }
        c.require(camera, type.c_str(), path);
        if (const json* persp = c.object(camera, "perspective", path)) {
            std::string pp = path + ".perspective";
            c.number(*persp, "yfov", pp, true);
            c.number(*persp, "znear", pp, true);
            c.number(*persp, "zfar", pp);
            c.number(*persp, "aspectRatio", pp);
        }
        if (const json* ortho = c.object(camera, "orthographic", path)) {
            for (const char* key : {"xmag", "ymag", "zfar", "znear"}) {
                c.number(*ortho, key, path + ".orthographic", true);
            }
        }
    });
    const json* ext = c.object(doc, "extensions", "");
    const json* punctual = ext != nullptr ? c.object(*ext, "KHR_lights_punctual", "extensions") : nullptr;
    if (punctual == nullptr) {
        return;
    }
    const std::string lp = "extensions.KHR_lights_punctual";
    const json* lights = c.array(*punctual, "lights", lp);
    for (size_t i = 0; lights != nullptr && i < lights->size(); ++i) {
        const json& light = (*lights)[i];
        std::string path = lp + "." + item("lights", i);
        if (!light.is_object()) {
            c.fail(path, type_mismatch("an object", light));
        }
        const std::string& type = c.string(light, "type", path, true)->get_ref<const std::string&>();
        if (type != "directional" && type != "point" && type != "spot") {
            c.fail(path + ".type", "'" + type + "' is not directional, point or spot");
        }
        c.numbers(light, "color", path, 3);
        c.number(light, "intensity", path);
        c.number(light, "range", path);
        if (const json* spot = c.object(light, "spot", path)) {
            c.number(*spot, "innerConeAngle", path + ".spot");
            c.number(*spot, "outerConeAngle", path + ".spot");
        }
    }
}

// Byte sources: buffers (with their files), bufferView ranges, image sources.
void check_buffers_and_images(const Checker& c, const DocumentSource& source, VettedFiles& files) {
    std::vector<uint64_t> buffer_lengths;
    std::vector<bool> fallback; // meshopt placeholders: never read, so no file and no bytes
    uint64_t total = 0;
    c.each("buffers", [&](const json& buffer, const std::string& path) {
        uint64_t length = *c.uint(buffer, "byteLength", path, true);
        buffer_lengths.push_back(length);
        if (const json* ext = c.object(buffer, "extensions", path)) {
            for (const char* name : MESHOPT_EXTENSIONS) {
                if (const json* meshopt = c.object(*ext, name, path + ".extensions")) {
                    c.boolean(*meshopt, "fallback", path + ".extensions." + name);
                }
            }
        }
        fallback.push_back(is_meshopt_fallback(buffer));
        if (fallback.back()) {
            c.string(buffer, "uri", path);
            return;
        }
        total += std::min(length, source.max_total_bytes + 1); // saturates: no overflow
        if (total > source.max_total_bytes) {
            c.fail(path + ".byteLength", "buffers total more than the limit of " +
                                             std::to_string(source.max_total_bytes) + " bytes");
        }
        const json* uri = c.string(buffer, "uri", path);
        if (uri == nullptr) {
            if (!source.is_glb || buffer_lengths.size() != 1 || !source.glb_bin_length) {
                c.fail(path, "no uri (only the first buffer of a GLB with a BIN chunk may omit it)");
            }
            if (length > *source.glb_bin_length) {
                c.fail(path + ".byteLength", std::to_string(length) + " is more than the GLB BIN chunk's " +
                                                 std::to_string(*source.glb_bin_length) + " bytes");
            }
            return;
        }
        const std::string& raw = uri->get_ref<const std::string&>();
        if (is_data_uri(raw)) {
            std::optional<std::vector<uint8_t>> data = decode_data_uri(raw);
            if (!data) {
                c.fail(path + ".uri", "data: URI is not valid base64");
            }
            if (data->size() < length) {
                c.fail(path + ".byteLength", std::to_string(length) + " but the data: URI holds " +
                                                 std::to_string(data->size()) + " bytes");
            }
            return;
        }
        std::optional<std::string> decoded = percent_decode(raw);
        if (!decoded) {
            c.fail(path + ".uri", "'" + raw + "' has a bad percent-encoding");
        }
        std::optional<std::filesystem::path> file = source.folder.resolve(*decoded);
        if (!file) {
            c.fail(path + ".uri", import::outside_folder_message(raw));
        }
        std::error_code ec;
        uint64_t size =
            std::filesystem::is_regular_file(*file, ec) ? std::filesystem::file_size(*file, ec) : 0;
        if (ec || !std::filesystem::is_regular_file(*file, ec)) {
            c.fail(path + ".uri", "cannot open '" + *decoded + "'");
        }
        if (size < length) {
            c.fail(path + ".byteLength",
                   std::to_string(length) + " but '" + *decoded + "' has " + std::to_string(size) + " bytes");
        }
        files.add(raw, *file, length);
    });
    // A byte range [byteOffset, + byteLength) of obj, inside its buffer; returns the buffer index.
    auto buffer_range = [&](const json& obj, const std::string& path) {
        c.index(obj, "buffer", path, buffer_lengths.size(), "buffers", true);
        uint64_t buffer = *c.uint(obj, "buffer", path);
        uint64_t offset = c.uint(obj, "byteOffset", path).value_or(0);
        uint64_t length = *c.uint(obj, "byteLength", path, true);
        // Both are below 2^53, so the sum cannot overflow 64 bits.
        if (length == 0 || offset + length > buffer_lengths[buffer]) {
            c.fail(path, "byteOffset " + std::to_string(offset) + " + byteLength " + std::to_string(length) +
                             " is outside the buffer (" + std::to_string(buffer_lengths[buffer]) + " bytes)");
        }
        return buffer;
    };
    c.each("bufferViews", [&](const json& view, const std::string& path) {
        uint64_t buffer = buffer_range(view, path);
        const char* meshopt = meshopt_extension_name(view);
        if (fallback[buffer] && meshopt == nullptr) {
            c.fail(path + ".buffer", "buffer " + std::to_string(buffer) +
                                         " is a meshopt fallback buffer, which holds no data; only a "
                                         "meshopt-compressed bufferView may use it");
        }
        if (meshopt != nullptr) {
            // The compressed range; meshopt.cpp checks the extension's other rules.
            std::string mp = path + ".extensions." + meshopt;
            const json& extensions = view["extensions"];
            if (extensions.contains(MESHOPT_EXTENSIONS[0]) && extensions.contains(MESHOPT_EXTENSIONS[1])) {
                c.fail(path + ".extensions", "EXT_ and KHR_meshopt_compression must not both compress one "
                                             "bufferView");
            }
            const json* ext = c.object(extensions, meshopt, path + ".extensions");
            uint64_t source_buffer = buffer_range(*ext, mp);
            if (fallback[source_buffer]) {
                c.fail(mp + ".buffer", "buffer " + std::to_string(source_buffer) +
                                           " is a fallback buffer, which holds no data");
            }
            c.uint(*ext, "byteStride", mp, true);
            c.uint(*ext, "count", mp, true);
            c.string(*ext, "mode", mp, true);
            c.string(*ext, "filter", mp);
        }
        if (std::optional<uint64_t> stride = c.uint(view, "byteStride", path)) {
            if (*stride < 4 || *stride > 252 || *stride % 4 != 0) {
                c.fail(path + ".byteStride", std::to_string(*stride) + " is not a multiple of 4 in 4..252");
            }
        }
        // tinygltf drops a target it does not know, so this is checked here.
        if (std::optional<uint64_t> target = c.uint(view, "target", path);
            target && *target != 34962 && *target != 34963) {
            c.fail(path + ".target",
                   std::to_string(*target) + " is not ARRAY_BUFFER (34962) or ELEMENT_ARRAY_BUFFER (34963)");
        }
    });
    c.each("images", [&](const json& image, const std::string& path) {
        c.string(image, "name", path);
        c.string(image, "mimeType", path);
        const json* uri = c.string(image, "uri", path);
        bool has_view = image.contains("bufferView");
        if ((uri != nullptr) == has_view) {
            c.fail(path, "needs exactly one of uri and bufferView");
        }
        c.index(image, "bufferView", path, c.count("bufferViews"), "bufferViews");
        if (uri == nullptr || is_data_uri(uri->get_ref<const std::string&>())) {
            return;
        }
        const std::string& raw = uri->get_ref<const std::string&>();
        std::optional<std::string> decoded = percent_decode(raw);
        if (!decoded) {
            c.fail(path + ".uri", "'" + raw + "' has a bad percent-encoding");
        }
        if (!source.folder.resolve(*decoded)) {
            c.fail(path + ".uri", import::outside_folder_message(raw));
        }
    });
}

} // namespace

bool is_supported_extension(const std::string& name) {
    // KHR_texture_basisu only through a texture's fallback source (textures without one are
    // refused in images.cpp's texture_image when the extension is required).
    static constexpr std::array<std::string_view, 12> supported{"KHR_materials_pbrSpecularGlossiness",
                                                                "KHR_materials_specular",
                                                                "KHR_materials_ior",
                                                                "KHR_texture_transform",
                                                                "KHR_mesh_quantization",
                                                                "KHR_lights_punctual",
                                                                "KHR_materials_emissive_strength",
                                                                "KHR_draco_mesh_compression",
                                                                "EXT_meshopt_compression",
                                                                "KHR_meshopt_compression",
                                                                "EXT_texture_webp",
                                                                "KHR_texture_basisu"};
    return std::find(supported.begin(), supported.end(), name) != supported.end();
}

std::vector<std::string> check_document(const Context& ctx, const json& doc, const DocumentSource& source,
                                        VettedFiles& files) {
    if (!doc.is_object()) {
        ctx.fail("", std::string("the top level is ") + doc.type_name() + ", not an object");
    }
    Checker c(ctx, doc);
    check_asset_and_extensions(c, doc);
    check_buffers_and_images(c, source, files);
    check_accessors(c);
    check_meshes(c);
    check_materials(c);
    check_scenes_and_nodes(c, doc, source);
    check_cameras_and_lights(c, doc);
    check_animations(c);
    std::vector<std::string> image_uris;
    c.each("images", [&](const json& image, const std::string&) {
        image_uris.push_back(image.value("uri", std::string()));
    });
    return image_uris;
}

} // namespace scene::gltf
