// The scene file (JSON version 1, docs/scene-file.md): parsing and validation. Every problem becomes one
// InputError line "FILE: key.path: problem" so the user can find and fix it.
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include <nlohmann/json.hpp>

#include "base/input_error.h"
#include "base/input_file.h"
#include "interface.h"
#include "scene/json_nesting.h"
#include "scene/json_place.h"
#include "scene/config/scene_config.h"

namespace scene {
namespace {

using nlohmann::json;

// nlohmann builds, copies and walks its value tree recursively in places, so a hostile file nested
// 100,000 deep must be stopped before parsing. The deepest valid scene nests 3 levels
// (points[i].orbit), so 64 leaves ample room.
constexpr int MAX_NESTING = 64;
// A scene file is a few hundred bytes; anything this large is a mistake, not a scene.
constexpr std::uintmax_t MAX_FILE_BYTES = 16u << 20;

// The typed readers: one overload per C++ type a scene key maps to.
void parse(const json& value, const JsonPlace& at, float& out) {
    const double number = at.number(value);
    at.require(std::abs(number) <= FLT_MAX, "number out of range");
    out = static_cast<float>(number);
}

void parse(const json& value, const JsonPlace& at, glm::vec3& out) {
    at.require(value.is_array() && value.size() == 3, "expected an array of 3 numbers");
    for (size_t i = 0; i < 3; ++i) {
        at.require(value[i].is_number(), "expected an array of 3 numbers");
        parse(value[i], at.index(i), out[static_cast<glm::length_t>(i)]);
    }
}

void parse(const json& value, const JsonPlace& at, bool& out) {
    out = at.boolean(value);
}

void parse(const json& value, const JsonPlace& at, std::string& out) {
    out = at.string(value);
}

// Checks applied to a value once read; each reports at the value's own location.
struct NoCheck {
    void operator()(const auto&, const JsonPlace&) const {}
};
void positive(float value, const JsonPlace& at) {
    at.require(value > 0.0f, "must be > 0");
}
void non_negative(float value, const JsonPlace& at) {
    at.require(value >= 0.0f, "must be >= 0");
}
void colour(const glm::vec3& value, const JsonPlace& at) {
    for (glm::length_t i = 0; i < 3; ++i) {
        at.index(static_cast<size_t>(i)).require(value[i] >= 0.0f, "must be >= 0");
    }
}
void non_zero(const glm::vec3& value, const JsonPlace& at) {
    at.require(value != glm::vec3(0.0f), "must not be zero");
}

// One JSON object: rejects keys outside `keys` up front, then reads the optional members.
class ObjectReader {
public:
    ObjectReader(const json& value, JsonPlace at, std::initializer_list<std::string_view> keys)
        : value_(value), at_(std::move(at)) {
        at_.known_keys(at_.object(value), keys);
    }

    const json* find(std::string_view key) const {
        const auto it = value_.find(key);
        return it == value_.end() ? nullptr : &*it;
    }
    bool has(std::string_view key) const { return find(key) != nullptr; }
    JsonPlace at(std::string_view key) const { return at_.key(key); }
    const JsonPlace& location() const { return at_; }

    // Reads `key` into `out` when present (else `out` keeps its default) and checks it.
    template <class T, class Check = NoCheck>
    bool read(std::string_view key, T& out, Check check = {}) const {
        const json* member = find(key);
        if (member == nullptr) {
            return false;
        }
        parse(*member, at(key), out);
        check(out, at(key));
        return true;
    }

private:
    const json& value_;
    JsonPlace at_;
};

// The "orbit" member of a camera or light; the keys it leaves out take `defaults`. A point light's
// orbit may also name its "center" (the origin when left out; a camera orbits its target).
std::optional<Orbit> read_orbit(const ObjectReader& owner, const Orbit& defaults, glm::vec3* center = nullptr) {
    const json* value = owner.find("orbit");
    if (value == nullptr) {
        return std::nullopt;
    }
    const ObjectReader object = center ? ObjectReader(*value, owner.at("orbit"), {"radius", "height", "speed", "center"})
                                       : ObjectReader(*value, owner.at("orbit"), {"radius", "height", "speed"});
    if (center) {
        object.read("center", *center);
    }
    Orbit orbit = defaults;
    object.read("radius", orbit.radius, positive);
    object.read("height", orbit.height);
    object.read("speed", orbit.speed);
    return orbit;
}

// constant / linear / quadratic live beside the colours in point and spot objects.
void read_attenuation(const ObjectReader& object, Attenuation& out) {
    object.read("constant", out.constant, non_negative);
    object.read("linear", out.linear, non_negative);
    object.read("quadratic", out.quadratic, non_negative);
    object.location().require(out.constant > 0.0f || out.linear > 0.0f || out.quadratic > 0.0f,
                              "constant, linear and quadratic must not all be 0");
}

// Two values that must be ordered: the message goes to the one the file set, so it names
// a key the user actually wrote.
void require_ordered(const ObjectReader& object, std::string_view low, std::string_view high, bool ok,
                     std::string_view low_problem, std::string_view high_problem) {
    if (!ok) {
        object.has(high) ? object.at(high).fail(high_problem) : object.at(low).fail(low_problem);
    }
}

CameraConfig parse_camera(const json& value, const JsonPlace& at) {
    const ObjectReader object(value, at, {"position", "target", "fov_deg", "near", "far", "orbit"});
    CameraConfig camera;
    object.read("position", camera.position);
    object.read("target", camera.target);
    if (object.read("fov_deg", camera.fov_deg)) {
        object.at("fov_deg").require(camera.fov_deg > 0.0f && camera.fov_deg < 180.0f,
                                     "must be > 0 and < 180");
    }
    object.read("near", camera.near_plane, positive);
    object.read("far", camera.far_plane, positive);
    require_ordered(object, "near", "far", camera.far_plane > camera.near_plane, "must be < far",
                    "must be > near");
    camera.orbit = read_orbit(object, DEFAULT_CAMERA_ORBIT);
    // An orbit (radius > 0) never reaches its target; a fixed camera must not sit on it.
    at.require(camera.orbit || glm::length(camera.target - camera.position) > 0.0f,
               "position and target must differ");
    return camera;
}

DirectionalConfig parse_directional(const json& value, const JsonPlace& at) {
    const ObjectReader object(value, at, {"direction", "ambient", "diffuse", "specular"});
    DirectionalConfig light;
    object.read("direction", light.direction, non_zero);
    object.read("ambient", light.ambient, colour);
    object.read("diffuse", light.diffuse, colour);
    object.read("specular", light.specular, colour);
    return light;
}

PointConfig parse_point(const json& value, const JsonPlace& at) {
    const ObjectReader object(
        value, at,
        {"position", "ambient", "diffuse", "specular", "constant", "linear", "quadratic", "orbit"});
    PointConfig light;
    object.read("position", light.position);
    object.read("ambient", light.ambient, colour);
    object.read("diffuse", light.diffuse, colour);
    object.read("specular", light.specular, colour);
    read_attenuation(object, light.attenuation);
    light.orbit = read_orbit(object, DEFAULT_LIGHT_ORBIT, &light.orbit_center);
    return light;
}

std::vector<PointConfig> parse_points(const json& value, const JsonPlace& at) {
    at.array(value);
    at.require(value.size() <= gpu::MAX_POINT_LIGHTS,
               "at most " + std::to_string(gpu::MAX_POINT_LIGHTS) + " point lights");
    std::vector<PointConfig> points;
    for (size_t i = 0; i < value.size(); ++i) {
        points.push_back(parse_point(value[i], at.index(i)));
    }
    return points;
}

SpotConfig parse_spot(const json& value, const JsonPlace& at) {
    const ObjectReader object(value, at,
                              {"on", "follow_camera", "position", "direction", "ambient", "diffuse",
                               "specular", "constant", "linear", "quadratic", "cutoff_deg",
                               "outer_cutoff_deg"});
    SpotConfig light;
    object.read("on", light.on);
    object.read("follow_camera", light.follow_camera);
    object.read("position", light.position);
    object.read("direction", light.direction, non_zero);
    object.read("ambient", light.ambient, colour);
    object.read("diffuse", light.diffuse, colour);
    object.read("specular", light.specular, colour);
    read_attenuation(object, light.attenuation);
    object.read("cutoff_deg", light.cutoff_deg, non_negative);
    if (object.read("outer_cutoff_deg", light.outer_cutoff_deg, positive)) {
        // cos() of the cone must stay positive for the cone to be a cone, not a half-space.
        object.at("outer_cutoff_deg").require(light.outer_cutoff_deg < 90.0f, "must be < 90");
    }
    require_ordered(object, "cutoff_deg", "outer_cutoff_deg", light.cutoff_deg <= light.outer_cutoff_deg,
                    "must be <= outer_cutoff_deg", "must be >= cutoff_deg");
    return light;
}

ShadowConfig parse_shadows(const json& value, const JsonPlace& at) {
    const ObjectReader object(value, at,
                              {"directional", "spot", "point", "map_size", "point_map_size", "filter_radius", "bias",
                               "normal_offset"});
    ShadowConfig shadows;
    object.read("directional", shadows.directional);
    object.read("spot", shadows.spot);
    object.read("point", shadows.point);
    // Checked before anything is allocated: a map is size x size texels per light (or cube face).
    auto read_size = [&](const char* key, uint32_t& out, uint32_t largest) {
        float size = float(out);
        if (object.read(key, size)) {
            object.at(key).require(size == std::floor(size) && size >= float(MIN_SHADOW_MAP_SIZE) &&
                                       size <= float(largest),
                                   "must be a whole number from " + std::to_string(MIN_SHADOW_MAP_SIZE) + " to " +
                                       std::to_string(largest));
            out = uint32_t(size);
        }
    };
    read_size("map_size", shadows.map_size, MAX_SHADOW_MAP_SIZE);
    read_size("point_map_size", shadows.point_map_size, MAX_POINT_SHADOW_MAP_SIZE);
    if (object.read("filter_radius", shadows.filter_radius, non_negative)) {
        object.at("filter_radius").require(shadows.filter_radius <= MAX_SHADOW_FILTER_RADIUS, "must be <= 8");
    }
    object.read("bias", shadows.bias, non_negative);
    object.read("normal_offset", shadows.normal_offset, non_negative);
    return shadows;
}

// `null` switches a light kind off; an object replaces the defaults of that kind.
template <class T, class Parse>
void parse_switchable(const ObjectReader& root, std::string_view key, std::optional<T>& out,
                      Parse parse_kind) {
    if (const json* value = root.find(key)) {
        out = value->is_null() ? std::nullopt : std::optional<T>(parse_kind(*value, root.at(key)));
    }
}

Shading parse_shading(const ObjectReader& root) {
    std::string name = "phong";
    root.read("shading", name);
    const std::optional<Shading> shading = parse_shading_name(name);
    root.at("shading").require(shading.has_value(), "expected phong, blinn or pbr");
    return *shading;
}

} // namespace

SceneConfig parse_scene_json(const std::string& text, const std::string& name) {
    const json document = parse_json_document(text, name, MAX_NESTING);
    const ObjectReader root(document, JsonPlace(name, ""),
                            {"version", "model", "background", "camera", "directional", "points", "spot",
                             "material", "shading", "environment", "light_cubes", "light_cube_size", "shadows"});
    SceneConfig config = default_scene_config();

    float version = 1.0f;
    root.read("version", version);
    root.at("version").require(version == 1.0f, "must be 1");

    std::string model;
    if (root.read("model", model)) {
        root.at("model").require(!model.empty(), "must not be empty");
        config.model = model;
    }
    root.read("background", config.background, colour);

    if (const json* camera = root.find("camera")) {
        config.camera = parse_camera(*camera, root.at("camera"));
        config.has_camera = true;
    }
    parse_switchable(root, "directional", config.directional, parse_directional);
    if (const json* points = root.find("points")) {
        config.points = parse_points(*points, root.at("points"));
    }
    parse_switchable(root, "spot", config.spot, parse_spot);
    config.has_lights = root.has("directional") || root.has("points") || root.has("spot");

    if (const json* material = root.find("material")) {
        const ObjectReader object(*material, root.at("material"), {"shininess"});
        float shininess = 0.0f;
        if (object.read("shininess", shininess, positive)) {
            config.shininess = shininess;
        }
    }
    config.shading = parse_shading(root);
    std::string environment;
    if (root.read("environment", environment)) {
        root.at("environment").require(!environment.empty(), "must not be empty");
        config.environment = environment;
    }
    root.read("light_cubes", config.light_cubes);
    root.read("light_cube_size", config.light_cube_size, positive);
    parse_switchable(root, "shadows", config.shadows, parse_shadows);
    return config;
}

SceneConfig parse_scene_file(const std::filesystem::path& file) {
    const std::string name = file.string();
    std::optional<base::InputFile> in = base::InputFile::open(file);
    if (!in) {
        throw base::InputError(name + ": cannot open file");
    }
    if (in->size() > MAX_FILE_BYTES) {
        throw base::InputError(name + ": file too large for a scene file");
    }
    std::vector<uint8_t> bytes;
    if (!in->read_all(bytes)) {
        throw base::InputError(name + ": cannot open file");
    }
    const std::string text(bytes.begin(), bytes.end());
    SceneConfig config = parse_scene_json(text, name);
    if (!config.model.empty()) {
        config.model = file.parent_path() / config.model; // an absolute model path stays as it is
    }
    if (!config.environment.empty()) {
        config.environment = file.parent_path() / config.environment;
    }
    return config;
}

} // namespace scene
