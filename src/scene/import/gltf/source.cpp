#include "scene/import/gltf/source.h"

#include <algorithm>
#include <initializer_list>

namespace scene::gltf {

namespace {

using nlohmann::json;

std::vector<std::string> strings(const json& doc, const char* key) {
    std::vector<std::string> out;
    auto it = doc.find(key);
    if (it != doc.end() && it->is_array()) {
        for (const json& name : *it) {
            if (name.is_string()) {
                out.push_back(name.get<std::string>());
            }
        }
    }
    return out;
}

bool has_extension(const json& obj, std::initializer_list<const char*> names) {
    auto ext = obj.find("extensions");
    return obj.is_object() && ext != obj.end() && ext->is_object() &&
           std::any_of(names.begin(), names.end(), [&](const char* name) { return ext->contains(name); });
}

// Whether any element of the top-level array `key` (or, with `nested`, of each element's array
// `nested`) carries one of the extensions.
bool any_uses(const json& doc, const char* key, std::initializer_list<const char*> names,
              const char* nested = nullptr) {
    auto array = doc.find(key);
    if (array == doc.end() || !array->is_array()) {
        return false;
    }
    return std::any_of(array->begin(), array->end(), [&](const json& element) {
        if (nested == nullptr) {
            return has_extension(element, names);
        }
        auto inner = element.is_object() ? element.find(nested) : element.end();
        return element.is_object() && inner != element.end() && inner->is_array() &&
               std::any_of(inner->begin(), inner->end(), [&](const json& e) { return has_extension(e, names); });
    });
}

} // namespace

SourceInfo describe_source(const json& doc, bool glb) {
    SourceInfo out;
    out.format = glb ? "GLB" : "glTF";
    out.extensions_used = strings(doc, "extensionsUsed");
    out.extensions_required = strings(doc, "extensionsRequired");
    // Quantized attributes are plain accessors; only the extension's name says they are used.
    bool quantized = std::find(out.extensions_used.begin(), out.extensions_used.end(), "KHR_mesh_quantization") !=
                     out.extensions_used.end();
    for (auto [name, used] : {
             std::pair{"draco", any_uses(doc, "meshes", {"KHR_draco_mesh_compression"}, "primitives")},
             std::pair{"meshopt", any_uses(doc, "bufferViews", {"EXT_meshopt_compression", "KHR_meshopt_compression"})},
             std::pair{"quantization", quantized},
             std::pair{"webp", any_uses(doc, "textures", {"EXT_texture_webp"})},
             std::pair{"basisu", any_uses(doc, "textures", {"KHR_texture_basisu"})},
         }) {
        if (used) {
            out.compression.push_back(name);
        }
    }
    return out;
}

} // namespace scene::gltf
