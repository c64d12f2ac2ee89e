// The scene file (JSON v1, docs/scene-file.md) and what it configures; scene/eval/frame_state.h
// evaluates it at time t.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "scene/model.h"
#include "scene/config/shadow_config.h"

namespace scene {

// At time t: (sin(speed t) radius, height, cos(speed t) radius) around a centre.
struct Orbit {
    float radius = 5.0f;
    float height = 1.0f;
    float speed = 0.5f;
};

// The default scene's orbits (docs/scene-file.md's defaults); keys missing from a file's "orbit" take these.
inline constexpr Orbit DEFAULT_CAMERA_ORBIT{5.0f, 1.0f, 0.5f};
inline constexpr Orbit DEFAULT_LIGHT_ORBIT{2.0f, 1.0f, 1.0f};

struct CameraConfig {
    glm::vec3 position{0.0f, 1.0f, 5.0f};
    glm::vec3 target{0.0f};
    float fov_deg = 45.0f; // vertical, as glm::perspective
    float near_plane = 0.1f;
    float far_plane = 100.0f;
    std::optional<Orbit> orbit; // around target
    // Not in the scene file (the world's up is +Y); a glTF camera (--camera) keeps its roll.
    glm::vec3 up{0.0f, 1.0f, 0.0f};
};

struct DirectionalConfig {
    glm::vec3 direction{-0.2f, -1.0f, -0.3f};
    glm::vec3 ambient{0.05f};
    glm::vec3 diffuse{0.4f};
    glm::vec3 specular{0.5f};
};

struct Attenuation {
    float constant = 1.0f;
    float linear = 0.09f;
    float quadratic = 0.032f;
};

struct PointConfig {
    glm::vec3 position{1.2f, 1.0f, 2.0f};
    glm::vec3 ambient{0.05f};
    glm::vec3 diffuse{0.8f};
    glm::vec3 specular{1.0f};
    Attenuation attenuation;
    std::optional<Orbit> orbit;
    // The orbit's "center" in the scene file (default the origin): fit_to_model moves the default
    // lights' orbit to the model's centre so that a model away from the origin is still lit.
    glm::vec3 orbit_center{0.0f};
};

struct SpotConfig {
    bool on = true;
    bool follow_camera = true; // the flashlight: at the camera, pointing where it looks
    glm::vec3 position{0.0f, 1.0f, 5.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f};
    glm::vec3 ambient{0.0f};
    glm::vec3 diffuse{1.0f};
    glm::vec3 specular{1.0f};
    Attenuation attenuation;
    float cutoff_deg = 12.5f;
    float outer_cutoff_deg = 15.0f;
};

enum class Shading { Phong, Blinn, Pbr };
inline constexpr int SHADING_COUNT = static_cast<int>(Shading::Pbr) + 1;
// "phong", "blinn", "pbr": the name the command line, the scene file and the batch file use.
const char* shading_name(Shading shading);
// The shading a name gives; nullopt for any other string.
std::optional<Shading> parse_shading_name(std::string_view name);

enum class DebugView { None, Normals, Tangents, Uv, Diffuse, Specular, Lighting, Shadow };
inline constexpr int DEBUG_VIEW_COUNT = static_cast<int>(DebugView::Shadow) + 1; // None included

struct SceneConfig {
    std::filesystem::path model; // empty: the built-in default scene (or MODEL on the command line)
    glm::vec3 background{0.1f};
    CameraConfig camera;
    std::optional<DirectionalConfig> directional = DirectionalConfig{};
    std::vector<PointConfig> points;
    std::optional<SpotConfig> spot = SpotConfig{};
    std::optional<float> shininess; // material.shininess: overrides every material
    Shading shading = Shading::Phong;
    // "environment": an equirectangular Radiance .hdr image, PBR shading's image-based light (empty: none).
    std::filesystem::path environment;
    bool light_cubes = true;
    float light_cube_size = 0.2f; // "light_cube_size"; fit_to_model scales it with the default lights
    std::optional<ShadowConfig> shadows; // none: nothing casts (a v1 file without the block)
    Bounds caster_bounds; // world bounds of the model, which the shadow maps cover (fit_to_model)

    // Which parts the file set explicitly. What it leaves unset is framed to the model
    // (camera, point-light orbits) or taken from the model's KHR_lights_punctual.
    bool has_camera = false;
    bool has_lights = false; // any of directional / points / spot given
};

// Parses a scene file; throws InputError "FILE: key.path: problem" (unknown key, wrong type, bad value).
// What the file leaves out is default_scene_config(); `model` is resolved against the file's folder.
SceneConfig parse_scene_file(const std::filesystem::path& file);
// Same, from JSON text (`model` as written); `name` is used in messages.
SceneConfig parse_scene_json(const std::string& text, const std::string& name);

// The original program's scene: directional light, one orbiting point light, flashlight on,
// orbiting camera.
SceneConfig default_scene_config();

// The scene file (JSON v1) that parse_scene_file reads back as `config`, every key written out, with
// the model path relative to `file`'s folder. Fitted values are kept as they are: the file sets
// camera and lights, so nothing is fitted again when it is loaded.
std::string write_scene_json(const SceneConfig& config, const std::filesystem::path& file);

// Fills what the scene file left unset from the model: camera and point-light orbits framed to
// the model's bounds (or `framed`, the extent over its animation), and the model's own lights
// (KHR_lights_punctual) when the file set none.
void fit_to_model(SceneConfig& config, const Model& model, const Bounds* framed = nullptr);

// What the default camera frames for a model whose `animations` play: the rest pose's bounds
// with nothing playing; else every draw's primitive box (grown by its morph targets' weighted
// deltas, scene/morph_targets.h) placed by the pose at ANIMATION_FRAMING_SAMPLES times spread
// evenly over the longest clip, so a walking figure stays in the frame. Skinned draws are bounded
// by each joint's box of influenced vertices placed by its joint matrix (a conservative bound for
// the rest shape: scene/eval/skinning.h, extend_by_skin; a skinned draw's morph deltas are not added).
constexpr uint32_t ANIMATION_FRAMING_SAMPLES = 64;
Bounds animated_bounds(const Model& model, const std::vector<uint32_t>& animations);

// The light kinds a comma-separated list of dir, point, spot names. Throws InputError naming
// `option` ("--lights") on an unknown name.
struct LightKinds {
    bool dir = false;
    bool point = false;
    bool spot = false;
};
LightKinds parse_light_kinds(const std::string& list, const std::string& option);

// Enables only the light kinds named in a comma-separated list of dir, point, spot (--lights).
// Throws InputError on an unknown name.
void apply_light_filter(SceneConfig& config, const std::string& list);

// --shadows: "off" turns shadows off; "on" makes every light kind cast; a list of kinds
// ("dir,spot") makes those cast and no others. Map sizes and filtering stay as the scene file's
// block (or, without one, its defaults) set them. Throws InputError on an unknown kind.
void apply_shadow_choice(SceneConfig& config, const std::string& choice);

// Replaces the camera with the model's glTF camera `index` (--camera N); throws InputError when
// the model has no such camera.
void use_model_camera(SceneConfig& config, const Model& model, uint32_t index);

} // namespace scene
