// write_scene_json: a SceneConfig as the scene file that reads back as the same configuration (the
// viewer's "Save scene").
#include <regex>

#include <nlohmann/json.hpp>

#include "scene/config/scene_config.h"

namespace scene {
namespace {

// Keys in the order of docs/scene-file.md; numbers as floats, so that 0.1f is written 0.1 (the
// shortest text that reads back as the same float).
using json = nlohmann::basic_json<nlohmann::ordered_map, std::vector, std::string, bool, std::int64_t,
                                  std::uint64_t, float>;

json vec(glm::vec3 v) {
    return json::array({v.x, v.y, v.z});
}

json orbit_json(const Orbit& orbit) {
    return {{"radius", orbit.radius}, {"height", orbit.height}, {"speed", orbit.speed}};
}

void put_attenuation(json& light, const Attenuation& attenuation) {
    light["constant"] = attenuation.constant;
    light["linear"] = attenuation.linear;
    light["quadratic"] = attenuation.quadratic;
}

json camera_json(const CameraConfig& camera) {
    json out = {{"position", vec(camera.position)}, {"target", vec(camera.target)},
                {"fov_deg", camera.fov_deg}, {"near", camera.near_plane}, {"far", camera.far_plane}};
    if (camera.orbit)
        out["orbit"] = orbit_json(*camera.orbit);
    return out;
}

json point_json(const PointConfig& point) {
    json out = {{"position", vec(point.position)}, {"ambient", vec(point.ambient)},
                {"diffuse", vec(point.diffuse)}, {"specular", vec(point.specular)}};
    put_attenuation(out, point.attenuation);
    if (point.orbit) {
        out["orbit"] = orbit_json(*point.orbit);
        out["orbit"]["center"] = vec(point.orbit_center);
    }
    return out;
}

json spot_json(const SpotConfig& spot) {
    json out = {{"on", spot.on},
                {"follow_camera", spot.follow_camera},
                {"position", vec(spot.position)},
                {"direction", vec(spot.direction)},
                {"ambient", vec(spot.ambient)},
                {"diffuse", vec(spot.diffuse)},
                {"specular", vec(spot.specular)}};
    put_attenuation(out, spot.attenuation);
    out["cutoff_deg"] = spot.cutoff_deg;
    out["outer_cutoff_deg"] = spot.outer_cutoff_deg;
    return out;
}

} // namespace

std::string write_scene_json(const SceneConfig& config, const std::filesystem::path& file) {
    json out;
    out["version"] = 1;
    if (!config.model.empty()) {
        std::filesystem::path folder = std::filesystem::absolute(file).parent_path();
        out["model"] = std::filesystem::absolute(config.model).lexically_relative(folder).generic_string();
    }
    if (!config.environment.empty()) {
        std::filesystem::path folder = std::filesystem::absolute(file).parent_path();
        out["environment"] =
            std::filesystem::absolute(config.environment).lexically_relative(folder).generic_string();
    }
    out["background"] = vec(config.background);
    out["camera"] = camera_json(config.camera);
    out["directional"] = nullptr;
    if (config.directional) {
        const DirectionalConfig& light = *config.directional;
        out["directional"] = {{"direction", vec(light.direction)}, {"ambient", vec(light.ambient)},
                              {"diffuse", vec(light.diffuse)}, {"specular", vec(light.specular)}};
    }
    out["points"] = json::array();
    for (const PointConfig& point : config.points)
        out["points"].push_back(point_json(point));
    out["spot"] = config.spot ? spot_json(*config.spot) : json(nullptr);
    if (config.shininess)
        out["material"] = {{"shininess", *config.shininess}};
    out["shading"] = shading_name(config.shading);
    out["light_cubes"] = config.light_cubes;
    out["light_cube_size"] = config.light_cube_size;
    out["shadows"] = nullptr; // written either way: a file without the block has none
    if (config.shadows) {
        const ShadowConfig& shadows = *config.shadows;
        out["shadows"] = {{"directional", shadows.directional}, {"spot", shadows.spot},
                          {"map_size", shadows.map_size},       {"filter_radius", shadows.filter_radius},
                          {"bias", shadows.bias},               {"normal_offset", shadows.normal_offset},
                          {"point", shadows.point},             {"point_map_size", shadows.point_map_size}};
    }
    // Vectors on one line each: [x, y, z].
    static const std::regex vector(R"(\[\s+(-?[0-9.e+-]+),\s+(-?[0-9.e+-]+),\s+(-?[0-9.e+-]+)\s+\])");
    // A name from the model that is not UTF-8 is written with U+FFFD for its bad bytes.
    return std::regex_replace(out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace), vector,
                              "[$1, $2, $3]") +
           "\n";
}

} // namespace scene
