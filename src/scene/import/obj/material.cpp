#include "scene/import/obj/material.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "base/input_error.h"

namespace scene::obj {

namespace {

// MTL's exponent range is 0 to 1000; 0 would make pow(x, 0) = 1, a highlight everywhere.
constexpr float MIN_SHININESS = 1.0f;
constexpr float MAX_SHININESS = 1024.0f; // the same ceiling as the roughness-derived exponent
constexpr float DEFAULT_SHININESS = 32.0f; // the original program's

glm::vec3 colour(const tinyobj::real_t* c) {
    return {float(c[0]), float(c[1]), float(c[2])};
}

class MaterialBuilder {
public:
    MaterialBuilder(const import::ModelFolder& folder, Model& out) : folder_(folder), out_(out) {}

    Material material(const tinyobj::material_t& m, const MtlFile& file, const MtlStatements& said) {
        Material mat;
        mat.name = m.name;
        mat.workflow = SpecularWorkflow::Phong;
        std::string where = "material '" + m.name + "'";
        mat.diffuse = ref(m.diffuse_texname, true, file, where + ": map_Kd");
        mat.specular = ref(m.specular_texname, true, file, where + ": map_Ks");
        mat.emissive = ref(m.emissive_texname, true, file, where + ": map_Ke");
        // `norm` names a normal map outright; map_Bump and bump are normal maps by the original
        // program's convention (Assimp's height map slot, which it sampled as normals).
        bool norm = !m.normal_texname.empty();
        mat.normal = norm ? ref(m.normal_texname, false, file, where + ": norm")
                          : ref(m.bump_texname, false, file, where + ": map_Bump");
        mat.normal_scale = float(norm ? m.normal_texopt.bump_multiplier : m.bump_texopt.bump_multiplier);
        if (!std::isfinite(mat.normal_scale)) {
            throw base::InputError(file.name + ": " + where + ": -bm is not a finite number");
        }
        // An absent Kd leaves the map alone (white); an absent Ks or Ke is none unless a map gives it.
        glm::vec3 kd = said.kd ? colour(m.diffuse) : glm::vec3(1.0f);
        float alpha = std::clamp(float(m.dissolve), 0.0f, 1.0f); // d, or 1 - Tr
        mat.diffuse_factor = glm::vec4(kd, alpha);
        mat.specular_factor = said.ks ? colour(m.specular) : glm::vec3(mat.specular.valid() ? 1.0f : 0.0f);
        mat.shininess = said.ns ? std::clamp(float(m.shininess), MIN_SHININESS, MAX_SHININESS) : DEFAULT_SHININESS;
        set_pbr_from_phong(mat);
        mat.emissive_factor = said.ke ? colour(m.emission) : glm::vec3(mat.emissive.valid() ? 1.0f : 0.0f);
        mat.alpha_mode = alpha < 1.0f ? AlphaMode::Blend : AlphaMode::Opaque;
        return mat;
    }

    std::vector<ImageSource> sources;

private:
    TextureRef ref(const std::string& texname, bool srgb, const MtlFile& file, const std::string& where) {
        TextureRef r;
        if (texname.empty()) {
            return r;
        }
        std::string written = texname;
        std::replace(written.begin(), written.end(), '\\', '/'); // Windows exporters' separators
        std::string relative = (file.folder / written).lexically_normal().generic_string();
        std::optional<std::filesystem::path> path = folder_.resolve(relative);
        std::string key = path ? path->string() : relative;
        auto [it, added] = texture_of_.try_emplace(key, int(out_.textures.size()));
        if (added) {
            Image image;
            image.name = written;
            image.source = "file " + written;
            out_.images.push_back(std::move(image));
            out_.textures.push_back(Texture{uint32_t(out_.images.size() - 1), Sampler{}});
            sources.push_back(ImageSource{path, written, file.name, where});
        }
        r.texture = it->second;
        Image& image = out_.images[out_.textures[size_t(r.texture)].image];
        (srgb ? image.used_as_srgb : image.used_as_linear) = true;
        return r;
    }

    const import::ModelFolder& folder_;
    Model& out_;
    std::map<std::string, int> texture_of_;
};

} // namespace

void set_pbr_from_phong(Material& material) {
    material.metallic_factor = 0.0f;
    // The inverse of the roughness-to-exponent mapping, shininess = 2 / roughness^4 - 2.
    material.roughness_factor = std::pow(2.0f / (material.shininess + 2.0f), 0.25f);
    material.specular_color = material.specular_factor;
    material.specular_weight = 1.0f;
}

std::vector<ImageSource> build_materials(const std::vector<tinyobj::material_t>& materials,
                                         const std::vector<MtlFile>& files, const import::ModelFolder& folder,
                                         Model& out) {
    MaterialBuilder builder(folder, out);
    size_t index = 0;
    for (const MtlFile& file : files) {
        for (const MtlStatements& said : file.statements) {
            out.materials.push_back(builder.material(materials[index++], file, said));
        }
    }
    return std::move(builder.sources);
}

} // namespace scene::obj
