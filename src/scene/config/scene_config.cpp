// The default scene and what adapts a scene to a model and to the command line: framing to the
// model's bounds, the model's own lights and cameras, and the --lights filter.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>

#include "base/input_error.h"
#include "interface.h"
#include "scene/config/scene_config.h"
#include "scene/eval/skinning.h"

namespace scene {
namespace {

// The bounding radius the original program's scene was built for: framing a model of this
// radius gives the light orbit of radius 2 (1.2 r) and a camera about 5 away, i.e. the original
// program. A model of radius r is lit as that scene scaled by r / REFERENCE_RADIUS.
constexpr float REFERENCE_RADIUS = 5.0f / 3.0f;
// Room around the bounding sphere, so the model does not touch the edges of the image.
constexpr float FRAME_MARGIN = 1.15f;
// glTF lights give only colour * intensity, but Phong lights need an ambient term too: the share of
// the colour that the reference directional light's ambient is (0.05).
constexpr float MODEL_LIGHT_AMBIENT = 0.05f;
// The share of a model light left at its glTF `range`, where the light should have faded out.
constexpr float RANGE_FALLOFF = 0.01f;

// The distance at which the reference attenuation falls to RANGE_FALLOFF (about 54, the
// "distance 50" row of LearnOpenGL's table): solves Kq d^2 + Kl d + Kc = 1 / RANGE_FALLOFF.
float reference_range() {
    const Attenuation a;
    const float c = a.constant - 1.0f / RANGE_FALLOFF;
    return (-a.linear + std::sqrt(a.linear * a.linear - 4.0f * a.quadratic * c)) / (2.0f * a.quadratic);
}

// Distances scale by `s`; Kl / s and Kq / s^2 keep F_att(s d) equal to the old F_att(d).
void scale_attenuation(Attenuation& attenuation, float s) {
    attenuation.linear /= s;
    attenuation.quadratic /= s * s;
}

// glTF range 0 means "no range": inverse-square falloff as glTF specifies, with Kc = 1 keeping it
// bounded next to the light. Otherwise the reference curve stretched to reach RANGE_FALLOFF at range.
Attenuation attenuation_for_range(float range) {
    if (range <= 0.0f) {
        return {1.0f, 0.0f, 1.0f};
    }
    Attenuation attenuation;
    scale_attenuation(attenuation, range / reference_range());
    return attenuation;
}

// Whether a cube of edge `cube` at `light` hides part of the sphere (centre, radius) from `eye`: it
// lies nearer than the centre and within the sphere's outline plus the cube's own angular size.
bool covers_sphere(const glm::vec3& eye, const glm::vec3& light, float cube, const glm::vec3& centre, float radius) {
    const glm::vec3 to_centre = centre - eye, to_light = light - eye;
    const float distance = glm::length(to_centre), light_distance = glm::length(to_light);
    if (distance <= radius || light_distance <= 0.0f) {
        return false; // the camera inside the sphere: no outline to keep clear
    }
    if (glm::dot(to_light, to_centre) / distance >= distance) {
        return false; // behind the centre: the model hides the cube rather than the other way round
    }
    const float outline = std::asin(radius / distance) + std::atan(cube * 0.87f / light_distance);
    const float angle = std::acos(std::clamp(glm::dot(to_light / light_distance, to_centre / distance), -1.0f, 1.0f));
    return angle < outline;
}

// The default lights start (t = 0) on the camera's side of the model, where their cubes can cover
// it (a standing figure's face): an orbit whose light covers the model's bounding sphere as the
// camera sees it at t = 0 is raised, in steps of a tenth of the radius, until it clears it.
void keep_cubes_off_model(SceneConfig& config, const glm::vec3& centre, float radius) {
    const CameraConfig& camera = config.camera;
    const glm::vec3 eye = camera.orbit ? camera.target + glm::vec3(0.0f, camera.orbit->height, camera.orbit->radius)
                                       : camera.position;
    for (PointConfig& point : config.points) {
        if (!point.orbit) {
            continue;
        }
        Orbit& orbit = *point.orbit;
        for (int step = 0; step < 100; ++step) {
            const glm::vec3 light = point.orbit_center + glm::vec3(0.0f, orbit.height, orbit.radius);
            if (!covers_sphere(eye, light, config.light_cube_size, centre, radius)) {
                break;
            }
            orbit.height += 0.1f * radius;
        }
    }
}

// The model's KHR_lights_punctual replace the defaults: the first directional light, the first
// spot (else the flashlight stays) and up to MAX_POINT_LIGHTS point lights, all fixed in place.
void use_model_lights(SceneConfig& config, const std::vector<Light>& lights) {
    config.directional.reset();
    config.points.clear();
    bool spot_taken = false;
    for (const Light& light : lights) {
        const glm::vec3 ambient = light.color * MODEL_LIGHT_AMBIENT;
        if (light.type == LightType::Directional && !config.directional) {
            config.directional = DirectionalConfig{light.direction, ambient, light.color, light.color};
        } else if (light.type == LightType::Point && config.points.size() < gpu::MAX_POINT_LIGHTS) {
            PointConfig point;
            point.position = light.position;
            point.ambient = ambient;
            point.diffuse = point.specular = light.color;
            point.attenuation = attenuation_for_range(light.range);
            config.points.push_back(point);
        } else if (light.type == LightType::Spot && !spot_taken) {
            SpotConfig spot; // ambient 0, as the reference flashlight
            spot.follow_camera = false;
            spot.position = light.position;
            spot.direction = light.direction;
            spot.diffuse = spot.specular = light.color;
            spot.attenuation = attenuation_for_range(light.range);
            spot.cutoff_deg = light.inner_cone_deg;
            spot.outer_cutoff_deg = light.outer_cone_deg;
            config.spot = spot;
            spot_taken = true;
        }
    }
}

} // namespace

SceneConfig default_scene_config() {
    SceneConfig config;
    config.camera.orbit = DEFAULT_CAMERA_ORBIT;
    PointConfig point;
    point.orbit = DEFAULT_LIGHT_ORBIT;
    config.points.push_back(point);
    return config;
}

Bounds animated_bounds(const Model& model, const std::vector<uint32_t>& animations) {
    if (animations.empty() || model.draws.empty())
        return model.bounds;
    float longest = 0.0f;
    for (uint32_t a : animations)
        longest = std::max(longest, model.rig.animations[a].duration);
    Pose pose;
    glm::vec3 lo(std::numeric_limits<float>::max());
    glm::vec3 hi(-std::numeric_limits<float>::max());
    for (uint32_t i = 0; i < ANIMATION_FRAMING_SAMPLES; ++i) {
        // The last sample sits just before the loop wraps, where the clip's end values hold.
        const double t = double(longest) * i / (ANIMATION_FRAMING_SAMPLES - 1) * (1.0 - 1e-6);
        evaluate_pose(model.rig, animations, t, pose);
        for (const Draw& draw : model.draws) {
            const Primitive& primitive = model.primitives[draw.primitive];
            if (draw.skin >= 0)
                continue; // bounded by its joints below
            Bounds box = primitive.bounds;
            if (primitive.morph >= 0) {
                // The morphed shape lies inside the base box grown by each target's weighted deltas.
                const NodeRest& node = model.rig.nodes[draw.node];
                box = morphed_bounds(box, model.morphs[size_t(primitive.morph)],
                                     {pose.weights.data() + node.weights_offset, node.weight_count});
            }
            extend_by_box(pose.node_world[draw.node], box.min, box.max, lo, hi);
        }
        for (const Skin& skin : model.rig.skins)
            extend_by_skin(skin, pose.joint_matrices, lo, hi);
    }
    return {lo, hi};
}

void fit_to_model(SceneConfig& config, const Model& model, const Bounds* framed) {
    const Bounds& bounds = framed ? *framed : model.bounds;
    const glm::vec3 center = bounds.center();
    const float radius = bounds.radius();
    config.caster_bounds = bounds; // over the clip when animated: the maps cover every pose
    // An empty or degenerate model has no size to frame: keep the reference scene around it.
    const bool sized = radius > 0.0f && std::isfinite(radius) && std::isfinite(center.x) &&
                       std::isfinite(center.y) && std::isfinite(center.z);
    const float r = sized ? radius : REFERENCE_RADIUS;
    const float s = r / REFERENCE_RADIUS;
    const glm::vec3 c = sized ? center : glm::vec3(0.0f);

    if (!config.has_camera) {
        CameraConfig& camera = config.camera;
        // The bounding sphere fills the vertical field of view, with FRAME_MARGIN to spare. The
        // orbit keeps the configured orbit's elevation and speed, at that distance from the centre.
        const float distance = r / std::sin(glm::radians(camera.fov_deg) * 0.5f) * FRAME_MARGIN;
        const Orbit shape = camera.orbit.value_or(DEFAULT_CAMERA_ORBIT);
        const float length = std::hypot(shape.radius, shape.height);
        camera.orbit = Orbit{shape.radius / length * distance, shape.height / length * distance, shape.speed};
        camera.target = c;
        // The reference 0.1 .. 100 scaled; far always reaches past the model's far side.
        camera.near_plane = 0.1f * s;
        camera.far_plane = std::max(100.0f * s, 2.0f * (distance + r));
    }
    if (config.has_lights) {
        return;
    }
    // The default lights scale with the model, falloff included, so any model is lit as the
    // reference scene is.
    for (PointConfig& point : config.points) {
        point.orbit_center = c;
        if (point.orbit) {
            point.orbit->radius *= s;
            point.orbit->height *= s;
        }
        scale_attenuation(point.attenuation, s);
    }
    if (config.spot) {
        scale_attenuation(config.spot->attenuation, s);
    }
    config.light_cube_size *= s;
    if (!model.lights.empty()) {
        use_model_lights(config, model.lights);
    } else if (sized) {
        keep_cubes_off_model(config, c, r);
    }
}

const char* shading_name(Shading shading) {
    switch (shading) {
    case Shading::Blinn:
        return "blinn";
    case Shading::Pbr:
        return "pbr";
    default:
        return "phong";
    }
}

std::optional<Shading> parse_shading_name(std::string_view name) {
    for (int i = 0; i < SHADING_COUNT; ++i) {
        if (name == shading_name(static_cast<Shading>(i)))
            return static_cast<Shading>(i);
    }
    return std::nullopt;
}

LightKinds parse_light_kinds(const std::string& list, const std::string& option) {
    LightKinds kinds;
    std::string_view rest = list;
    while (true) {
        const size_t comma = rest.find(',');
        const std::string_view name = rest.substr(0, comma);
        if (name == "dir") {
            kinds.dir = true;
        } else if (name == "point") {
            kinds.point = true;
        } else if (name == "spot") {
            kinds.spot = true;
        } else {
            throw base::InputError(option + ": unknown light kind '" + std::string(name) +
                                   "' (expected dir, point, spot)");
        }
        if (comma == std::string_view::npos) {
            break;
        }
        rest.remove_prefix(comma + 1);
    }
    return kinds;
}

void apply_light_filter(SceneConfig& config, const std::string& list) {
    const LightKinds kinds = parse_light_kinds(list, "--lights");
    if (!kinds.dir) {
        config.directional.reset();
    }
    if (!kinds.point) {
        config.points.clear();
    }
    if (!kinds.spot) {
        config.spot.reset();
    }
}

void apply_shadow_choice(SceneConfig& config, const std::string& choice) {
    if (choice == "off") {
        config.shadows.reset();
        return;
    }
    const LightKinds kinds =
        choice == "on" ? LightKinds{true, true, true} : parse_light_kinds(choice, "--shadows");
    if (!config.shadows) {
        config.shadows = ShadowConfig{};
    }
    config.shadows->directional = kinds.dir;
    config.shadows->point = kinds.point;
    config.shadows->spot = kinds.spot;
}

void use_model_camera(SceneConfig& config, const Model& model, uint32_t index) {
    if (index >= model.cameras.size()) {
        const size_t count = model.cameras.size();
        throw base::InputError("--camera: model has " + std::to_string(count) +
                               (count == 1 ? " camera" : " cameras"));
    }
    const Camera& source = model.cameras[index];
    CameraConfig camera;
    camera.position = glm::vec3(source.world[3]);
    // glTF cameras look down their local -Z with +Y up; a scaled node still gives the axes.
    const glm::vec3 forward = -glm::vec3(source.world[2]);
    camera.target = camera.position + (forward == glm::vec3(0.0f) ? glm::vec3(0.0f, 0.0f, -1.0f) : forward);
    camera.up = glm::vec3(source.world[1]);
    camera.fov_deg = source.yfov_deg;
    camera.near_plane = source.znear;
    // glTF's infinite projection (zfar 0): far enough for the whole model, keeping the reference
    // near : far ratio of 1 : 1000 at least.
    const float reach = glm::length(model.bounds.center() - camera.position) + model.bounds.radius();
    camera.far_plane = source.zfar > 0.0f ? source.zfar : std::max(source.znear * 1000.0f, 2.0f * reach);
    config.camera = camera;
    config.has_camera = true;
}

} // namespace scene
