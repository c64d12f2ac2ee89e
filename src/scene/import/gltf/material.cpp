#include "scene/import/gltf/material.h"
#include "scene/import/gltf/images.h"

#include <cmath>

namespace scene::gltf {

namespace {

// GL enums named by the glTF sampler schema.
constexpr int GL_NEAREST = 9728;
constexpr int GL_LINEAR = 9729;
constexpr int GL_NEAREST_MIPMAP_NEAREST = 9984;
constexpr int GL_LINEAR_MIPMAP_NEAREST = 9985;
constexpr int GL_NEAREST_MIPMAP_LINEAR = 9986;
constexpr int GL_LINEAR_MIPMAP_LINEAR = 9987;
constexpr int GL_CLAMP_TO_EDGE = 33071;
constexpr int GL_MIRRORED_REPEAT = 33648;
constexpr int GL_REPEAT = 10497;

double number_or(const tinygltf::Value& obj, const char* key, double fallback) {
    return obj.Has(key) && obj.Get(key).IsNumber() ? obj.Get(key).GetNumberAsDouble() : fallback;
}

template <int N>
glm::vec<N, float> numbers_or(const tinygltf::Value& obj, const char* key, glm::vec<N, float> v) {
    if (obj.Has(key) && obj.Get(key).IsArray() && obj.Get(key).ArrayLen() == N) {
        for (int i = 0; i < N; ++i) {
            v[i] = float(obj.Get(key).Get(i).GetNumberAsDouble());
        }
    }
    return v;
}

template <int N> glm::vec<N, float> to_vec(const std::vector<double>& values, glm::vec<N, float> v) {
    if (values.size() == N) {
        for (int i = 0; i < N; ++i) {
            v[i] = float(values[size_t(i)]);
        }
    }
    return v;
}

const tinygltf::Value* find_extension(const tinygltf::ExtensionMap& extensions, const char* name) {
    auto it = extensions.find(name);
    return it == extensions.end() ? nullptr : &it->second;
}

class MaterialBuilder {
public:
    MaterialBuilder(Context& ctx, const tinygltf::Model& model, bool pbr_maps, Model& out)
        : ctx_(ctx), model_(model), pbr_maps_(pbr_maps), out_(out) {}

    // A texture reference from a textureInfo's parts (core textureInfo or an extension's Value).
    TextureRef ref(int index, int texcoord, const tinygltf::Value* transform, const std::string& path) {
        TextureRef r;
        if (index < 0) {
            return r;
        }
        r.texture = index;
        if (transform != nullptr && transform->IsObject()) {
            glm::vec2 offset = numbers_or<2>(*transform, "offset", glm::vec2(0.0f));
            glm::vec2 scale = numbers_or<2>(*transform, "scale", glm::vec2(1.0f));
            float rotation = float(number_or(*transform, "rotation", 0.0));
            texture_transform_rows(offset, rotation, scale, r.transform_row0, r.transform_row1);
            texcoord = int(number_or(*transform, "texCoord", texcoord));
        }
        if (texcoord < 0 || texcoord > 1) {
            ctx_.warn(path,
                      "texCoord " + std::to_string(texcoord) + " is not supported (only 0 and 1); using 0");
            texcoord = 0;
        }
        r.texcoord = uint32_t(texcoord);
        return r;
    }
    TextureRef ref(const tinygltf::TextureInfo& info, const std::string& path) {
        return ref(info.index, info.texCoord, find_extension(info.extensions, "KHR_texture_transform"), path);
    }
    TextureRef ref(const tinygltf::Value& parent, const char* key, const std::string& path) {
        if (!parent.Has(key)) {
            return {};
        }
        const tinygltf::Value& info = parent.Get(key);
        const tinygltf::Value* transform = nullptr;
        if (info.Has("extensions") && info.Get("extensions").Has("KHR_texture_transform")) {
            transform = &info.Get("extensions").Get("KHR_texture_transform");
        }
        return ref(int(number_or(info, "index", -1)), int(number_or(info, "texCoord", 0)), transform,
                   path + "." + key);
    }

    void mark(const TextureRef& r, bool srgb) {
        if (!r.valid()) {
            return;
        }
        Image& image = out_.images[out_.textures[size_t(r.texture)].image];
        (srgb ? image.used_as_srgb : image.used_as_linear) = true;
    }

    Material material(const tinygltf::Material& m, const std::string& path) {
        Material mat;
        mat.name = m.name;
        const tinygltf::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
        std::string pbr_path = path + ".pbrMetallicRoughness";
        mat.diffuse_factor = to_vec<4>(pbr.baseColorFactor, glm::vec4(1.0f));
        mat.diffuse = ref(pbr.baseColorTexture, pbr_path + ".baseColorTexture");
        mat.metallic_factor = float(pbr.metallicFactor);
        mat.roughness_factor = float(pbr.roughnessFactor);
        if (const tinygltf::Value* sg = find_extension(m.extensions, "KHR_materials_pbrSpecularGlossiness")) {
            std::string p = path + ".extensions.KHR_materials_pbrSpecularGlossiness";
            mat.workflow = SpecularWorkflow::SpecularGlossiness;
            mat.diffuse_factor = numbers_or<4>(*sg, "diffuseFactor", glm::vec4(1.0f));
            mat.diffuse = ref(*sg, "diffuseTexture", p);
            mat.specular_factor = numbers_or<3>(*sg, "specularFactor", glm::vec3(1.0f));
            mat.glossiness_factor = float(number_or(*sg, "glossinessFactor", 1.0));
            mat.specular = ref(*sg, "specularGlossinessTexture", p);
            mat.gloss_in_specular_alpha = mat.specular.valid();
        } else if (const tinygltf::Value* spec = find_extension(m.extensions, "KHR_materials_specular")) {
            std::string p = path + ".extensions.KHR_materials_specular";
            mat.workflow = SpecularWorkflow::SpecularExtension;
            mat.specular_color = numbers_or<3>(*spec, "specularColorFactor", glm::vec3(1.0f));
            mat.specular_weight = float(number_or(*spec, "specularFactor", 1.0));
            mat.specular_factor = mat.specular_color * mat.specular_weight;
            mat.specular = ref(*spec, "specularColorTexture", p);
            mat.specular_strength = ref(*spec, "specularTexture", p);
            mat.metallic_roughness =
                ref(pbr.metallicRoughnessTexture, pbr_path + ".metallicRoughnessTexture");
        } else {
            mat.workflow = SpecularWorkflow::MetallicRoughness;
            mat.specular = ref(pbr.metallicRoughnessTexture, pbr_path + ".metallicRoughnessTexture");
        }
        const tinygltf::NormalTextureInfo& normal = m.normalTexture;
        mat.normal = ref(normal.index, normal.texCoord,
                         find_extension(normal.extensions, "KHR_texture_transform"), path + ".normalTexture");
        mat.normal_scale = float(normal.scale);
        const tinygltf::OcclusionTextureInfo& occlusion = m.occlusionTexture;
        mat.occlusion =
            ref(occlusion.index, occlusion.texCoord,
                find_extension(occlusion.extensions, "KHR_texture_transform"), path + ".occlusionTexture");
        mat.occlusion_strength = float(occlusion.strength);
        if (const tinygltf::Value* ior = find_extension(m.extensions, "KHR_materials_ior")) {
            mat.ior = float(number_or(*ior, "ior", 1.5));
        }
        mat.emissive = ref(m.emissiveTexture, path + ".emissiveTexture");
        mat.emissive_factor = to_vec<3>(m.emissiveFactor, glm::vec3(0.0f));
        if (const tinygltf::Value* strength =
                find_extension(m.extensions, "KHR_materials_emissive_strength")) {
            mat.emissive_factor *= float(number_or(*strength, "emissiveStrength", 1.0));
        }
        mat.alpha_mode = m.alphaMode == "MASK"    ? AlphaMode::Mask
                         : m.alphaMode == "BLEND" ? AlphaMode::Blend
                                                  : AlphaMode::Opaque;
        mat.alpha_cutoff = float(m.alphaCutoff);
        mat.double_sided = m.doubleSided;

        if (!pbr_maps_) {
            mat.occlusion = {};
            mat.metallic_roughness = {};
            mat.specular_strength = {};
        }
        mark(mat.diffuse, true);
        mark(mat.specular, mat.workflow != SpecularWorkflow::MetallicRoughness);
        mark(mat.normal, false);
        mark(mat.emissive, true);
        mark(mat.occlusion, false);
        mark(mat.metallic_roughness, false);
        mark(mat.specular_strength, false);
        return mat;
    }

    Sampler sampler(const tinygltf::Sampler& s, const std::string& path) {
        Sampler out;
        std::string bad;
        auto note = [&](const char* key, int value) {
            bad += std::string(bad.empty() ? "" : ", ") + key + " " + std::to_string(value);
        };
        if (s.magFilter == GL_NEAREST || s.magFilter == GL_LINEAR) {
            out.mag_filter = s.magFilter == GL_NEAREST ? Filter::Nearest : Filter::Linear;
        } else if (s.magFilter != -1) {
            note("magFilter", s.magFilter);
        }
        switch (s.minFilter) {
        case -1:
            break;
        case GL_NEAREST:
        case GL_LINEAR:
            out.min_filter = s.minFilter == GL_NEAREST ? Filter::Nearest : Filter::Linear;
            out.use_mipmaps = false;
            break;
        case GL_NEAREST_MIPMAP_NEAREST:
        case GL_LINEAR_MIPMAP_NEAREST:
        case GL_NEAREST_MIPMAP_LINEAR:
        case GL_LINEAR_MIPMAP_LINEAR:
            out.min_filter =
                (s.minFilter == GL_NEAREST_MIPMAP_NEAREST || s.minFilter == GL_NEAREST_MIPMAP_LINEAR)
                    ? Filter::Nearest
                    : Filter::Linear;
            out.mip_filter = s.minFilter >= GL_NEAREST_MIPMAP_LINEAR ? Filter::Linear : Filter::Nearest;
            break;
        default:
            note("minFilter", s.minFilter);
        }
        auto wrap = [&](const char* key, int value, Wrap& dst) {
            if (value == GL_REPEAT || value == GL_CLAMP_TO_EDGE || value == GL_MIRRORED_REPEAT) {
                dst = value == GL_REPEAT          ? Wrap::Repeat
                      : value == GL_CLAMP_TO_EDGE ? Wrap::ClampToEdge
                                                  : Wrap::MirroredRepeat;
            } else {
                note(key, value);
            }
        };
        wrap("wrapS", s.wrapS, out.wrap_s);
        wrap("wrapT", s.wrapT, out.wrap_t);
        if (!bad.empty()) {
            ctx_.warn(path, "invalid " + bad + "; using the defaults (linear, repeat) for those");
        }
        return out;
    }

    void build() {
        for (size_t i = 0; i < model_.images.size(); ++i) {
            const tinygltf::Image& src = model_.images[i];
            Image image;
            image.source = src.bufferView >= 0 ? "bufferView " + std::to_string(src.bufferView)
                           : is_data(src.uri)  ? std::string("data: URI")
                                               : "file " + src.uri;
            image.name = !src.name.empty()                       ? src.name
                         : !src.uri.empty() && !is_data(src.uri) ? src.uri
                                                                 : "image " + std::to_string(i);
            out_.images.push_back(std::move(image));
        }
        std::vector<Sampler> samplers;
        for (size_t i = 0; i < model_.samplers.size(); ++i) {
            samplers.push_back(sampler(model_.samplers[i], item("samplers", i)));
        }
        for (size_t i = 0; i < model_.textures.size(); ++i) {
            const tinygltf::Texture& src = model_.textures[i];
            Texture texture;
            texture.image = texture_image(ctx_, model_, i);
            if (src.sampler >= 0) {
                texture.sampler = samplers[size_t(src.sampler)];
            }
            out_.textures.push_back(texture);
        }
        for (size_t i = 0; i < model_.materials.size(); ++i) {
            out_.materials.push_back(material(model_.materials[i], item("materials", i)));
        }
    }

private:
    static bool is_data(const std::string& uri) { return uri.starts_with("data:"); }

    Context& ctx_;
    const tinygltf::Model& model_;
    bool pbr_maps_;
    Model& out_;
};

} // namespace

void texture_transform_rows(glm::vec2 offset, float rotation, glm::vec2 scale, glm::vec3& row0,
                            glm::vec3& row1) {
    // KHR_texture_transform: T = translate(offset), R = [[cos, sin], [-sin, cos]], S = scale;
    // uv' = (T * R * S) * (u, v, 1).
    float c = std::cos(rotation);
    float s = std::sin(rotation);
    row0 = glm::vec3(c * scale.x, s * scale.y, offset.x);
    row1 = glm::vec3(-s * scale.x, c * scale.y, offset.y);
}

void build_materials(Context& ctx, const tinygltf::Model& model, bool pbr_maps, Model& out) {
    MaterialBuilder(ctx, model, pbr_maps, out).build();
}

} // namespace scene::gltf
