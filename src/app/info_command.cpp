// `vkphong info [MODEL] [--json]`: what the loader made of a model, as text or one JSON object.
// Loader warnings reach stderr from the loader itself; InputError propagates to main (exit 2).
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "app/assets.h"
#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/printable.h"
#include "scene/import/model_loader.h"

namespace app {

namespace {

struct InfoOptions {
    std::string model;
    bool json = false;
    bool recompute_tangents = false;
    bool allow_external_uris = false;
};

const char* workflow_name(scene::SpecularWorkflow w) {
    switch (w) {
    case scene::SpecularWorkflow::SpecularGlossiness:
        return "specular-glossiness";
    case scene::SpecularWorkflow::SpecularExtension:
        return "specular-extension";
    case scene::SpecularWorkflow::Phong:
        return "phong";
    default:
        return "metallic-roughness";
    }
}

const char* light_type_name(scene::LightType t) {
    return t == scene::LightType::Directional ? "directional"
           : t == scene::LightType::Spot      ? "spot"
                                              : "point";
}

const char* tangent_source(const scene::Primitive& p) {
    return p.tangents_generated ? "generated" : p.tangents_from_file ? "read" : "none";
}

nlohmann::json vec(glm::vec3 v) {
    return {v.x, v.y, v.z};
}

const char* interpolation_name(scene::Interpolation i) {
    return i == scene::Interpolation::Step ? "STEP" : i == scene::Interpolation::CubicSpline ? "CUBICSPLINE" : "LINEAR";
}

nlohmann::json describe_animations(const scene::Rig& rig) {
    nlohmann::json animations = nlohmann::json::array();
    for (const scene::Animation& a : rig.animations) {
        // The interpolations its channels use, in the order LINEAR, STEP, CUBICSPLINE.
        nlohmann::json interpolations = nlohmann::json::array();
        for (scene::Interpolation i :
             {scene::Interpolation::Linear, scene::Interpolation::Step, scene::Interpolation::CubicSpline}) {
            for (const scene::AnimationChannel& c : a.channels) {
                if (a.samplers[c.sampler].interpolation == i) {
                    interpolations.push_back(interpolation_name(i));
                    break;
                }
            }
        }
        animations.push_back({{"name", a.name},
                              {"channels", a.channels.size()},
                              {"duration", a.duration},
                              {"interpolations", interpolations}});
    }
    return animations;
}

// Everything `info` reports, in one structure; the text form is printed from it too.
nlohmann::json describe(const scene::Model& m) {
    using nlohmann::json;
    json out;
    out["model"] = m.path;
    out["format"] = m.source.format;
    out["extensions"] = {{"used", m.source.extensions_used}, {"required", m.source.extensions_required}};
    out["compression"] = m.source.compression;
    size_t triangles = 0;
    json primitives = json::array();
    for (const scene::Primitive& p : m.primitives) {
        triangles += p.index_count / 3;
        primitives.push_back({{"mesh", p.mesh_name},
                              {"vertices", p.vertex_count},
                              {"triangles", p.index_count / 3},
                              {"material", p.material},
                              {"tangents", tangent_source(p)}});
    }
    out["counts"] = {
        {"nodes", m.node_count},   {"meshes", m.mesh_count},        {"primitives", m.primitives.size()},
        {"draws", m.draws.size()}, {"vertices", m.vertices.size()}, {"triangles", triangles}};
    out["primitives"] = primitives;
    json materials = json::array();
    for (const scene::Material& mat : m.materials) {
        json maps = json::array();
        for (auto [name, ref] : {std::pair{"diffuse", &mat.diffuse}, std::pair{"specular", &mat.specular},
                                 std::pair{"normal", &mat.normal}, std::pair{"emissive", &mat.emissive}}) {
            if (ref->valid()) {
                maps.push_back(name);
            }
        }
        materials.push_back({{"name", mat.name}, {"workflow", workflow_name(mat.workflow)}, {"maps", maps}});
    }
    out["materials"] = materials;
    json textures = json::array();
    for (const scene::Texture& t : m.textures) {
        textures.push_back({{"image", t.image}, {"mipmaps", t.sampler.use_mipmaps}});
    }
    out["textures"] = textures;
    json images = json::array();
    for (const scene::Image& img : m.images) {
        images.push_back({{"name", img.name},
                          {"width", img.width},
                          {"height", img.height},
                          {"srgb", img.used_as_srgb},
                          {"linear", img.used_as_linear},
                          {"source", img.source}});
    }
    out["images"] = images;
    json lights = json::array();
    for (const scene::Light& l : m.lights) {
        lights.push_back({{"name", l.name},
                          {"type", light_type_name(l.type)},
                          {"color", vec(l.color)},
                          {"position", vec(l.position)},
                          {"direction", vec(l.direction)}});
    }
    out["lights"] = lights;
    json cameras = json::array();
    for (const scene::Camera& c : m.cameras) {
        cameras.push_back(
            {{"name", c.name}, {"yfov_deg", c.yfov_deg}, {"position", vec(glm::vec3(c.world[3]))}});
    }
    out["cameras"] = cameras;
    out["animations"] = describe_animations(m.rig);
    json skins = json::array();
    for (const scene::Skin& skin : m.rig.skins) {
        skins.push_back({{"name", skin.name}, {"joints", skin.joints.size()}});
    }
    out["skins"] = skins;
    out["bounds"] = {{"min", vec(m.bounds.min)}, {"max", vec(m.bounds.max)}};
    out["warnings"] = m.warnings;
    return out;
}

// A string from the model (a name, a URI, an extension) as one printable line.
std::string text(const nlohmann::json& value) {
    return printable(value.get<std::string>());
}

std::string join(const nlohmann::json& names) {
    std::string s;
    for (const auto& n : names) {
        s += (s.empty() ? "" : " ") + text(n);
    }
    return s.empty() ? "none" : s;
}

void print_text(const nlohmann::json& d) {
    const auto& c = d["counts"];
    std::cout << "model: " << text(d["model"]) << "\n"
              << "format: " << text(d["format"]) << "\n"
              << "extensions used: " << join(d["extensions"]["used"]) << "\n"
              << "extensions required: " << join(d["extensions"]["required"]) << "\n"
              << "compression: " << join(d["compression"]) << "\n"
              << "nodes: " << c["nodes"] << ", meshes: " << c["meshes"] << ", primitives: " << c["primitives"]
              << ", draws: " << c["draws"] << ", vertices: " << c["vertices"]
              << ", triangles: " << c["triangles"] << "\n";
    std::cout << "primitives:\n";
    for (size_t i = 0; i < d["primitives"].size(); ++i) {
        const auto& p = d["primitives"][i];
        std::cout << "  [" << i << "] mesh \"" << text(p["mesh"]) << "\": " << p["vertices"]
                  << " vertices, " << p["triangles"] << " triangles, material " << p["material"]
                  << ", tangents " << text(p["tangents"]) << "\n";
    }
    std::cout << "materials: " << d["materials"].size() << "\n";
    for (size_t i = 0; i < d["materials"].size(); ++i) {
        const auto& m = d["materials"][i];
        std::cout << "  [" << i << "] \"" << text(m["name"])
                  << "\": " << text(m["workflow"]) << ", maps: " << join(m["maps"]) << "\n";
    }
    std::cout << "textures: " << d["textures"].size() << "\n";
    for (size_t i = 0; i < d["textures"].size(); ++i) {
        std::cout << "  [" << i << "] image " << d["textures"][i]["image"] << "\n";
    }
    std::cout << "images: " << d["images"].size() << "\n";
    for (size_t i = 0; i < d["images"].size(); ++i) {
        const auto& img = d["images"][i];
        std::string use = img["srgb"].get<bool>() ? (img["linear"].get<bool>() ? "sRGB+linear" : "sRGB")
                                                  : (img["linear"].get<bool>() ? "linear" : "unused");
        std::cout << "  [" << i << "] \"" << text(img["name"]) << "\": " << img["width"] << "x"
                  << img["height"] << ", " << use << ", " << text(img["source"]) << "\n";
    }
    std::cout << "lights: " << d["lights"].size() << "\n";
    for (const auto& l : d["lights"]) {
        std::cout << "  " << text(l["type"]) << " \"" << text(l["name"])
                  << "\" color " << l["color"].dump() << " at " << l["position"].dump() << "\n";
    }
    std::cout << "cameras: " << d["cameras"].size() << "\n";
    for (const auto& cam : d["cameras"]) {
        std::cout << "  \"" << text(cam["name"]) << "\" yfov " << cam["yfov_deg"] << " deg at "
                  << cam["position"].dump() << "\n";
    }
    std::cout << "animations: " << d["animations"].size() << "\n";
    for (size_t i = 0; i < d["animations"].size(); ++i) {
        const auto& a = d["animations"][i];
        std::cout << "  [" << i << "] \"" << text(a["name"]) << "\": " << a["channels"]
                  << " channels, " << a["duration"].get<double>() << " s, " << join(a["interpolations"]) << "\n";
    }
    std::cout << "skins: " << d["skins"].size() << "\n";
    for (const auto& skin : d["skins"]) {
        std::cout << "  \"" << text(skin["name"]) << "\": " << skin["joints"] << " joints\n";
    }
    std::cout << "bounds: " << d["bounds"]["min"].dump() << " .. " << d["bounds"]["max"].dump() << "\n";
}

int run_info(const InfoOptions& opts) {
    scene::LoadOptions load;
    load.recompute_tangents = opts.recompute_tangents;
    load.allow_external_uris = opts.allow_external_uris;
    std::filesystem::path path =
        opts.model.empty() ? default_model_path() : std::filesystem::path(opts.model);
    nlohmann::json description = describe(scene::load_model(path, load));
    if (opts.json) {
        std::cout << dump_json(description) << "\n";
    } else {
        print_text(description);
    }
    return EXIT_OK;
}

} // namespace

void register_info_command(CLI::App& root, CommandAction& selected) {
    auto opts = std::make_shared<InfoOptions>();
    CLI::App* command = root.add_subcommand(
        "info", "what was loaded: format, extensions, compression, nodes, meshes, primitives, triangles, "
                "materials, textures, tangents, animations, skins");
    command->add_option("MODEL", opts->model,
                        "glTF 2.0 file (.gltf or .glb) or OBJ file (.obj); default: the built-in scene");
    command->add_flag("--json", opts->json, "print one JSON object instead of text");
    command->add_flag("--recompute-tangents", opts->recompute_tangents,
                      "ignore TANGENT attributes and generate tangents for normal-mapped primitives");
    command->add_flag("--allow-external-uris", opts->allow_external_uris,
                      "allow absolute URIs and URIs that climb out of the model's folder");
    command->callback([opts, &selected] { selected = [opts] { return run_info(*opts); }; });
}

} // namespace app
