// A scene configuration evaluated at time t: the uniform blocks the shaders read, and the
// features the frame is drawn with, which the renderer's pipelines are specialised by.
#pragma once
#include <cstdint>
#include <optional>

#include <glm/glm.hpp>

#include "interface.h"
#include "scene/animation.h"
#include "scene/config/scene_config.h"

namespace scene {

// What a frame draws with, beside its uniform data (render::LitVariant is keyed by it).
struct FrameFeatures {
    uint32_t point_lights = 0; // lights [0, point_lights) of the points block are lit
    bool directional = false;
    bool spot = false;
    Shading shading = Shading::Phong;
    DebugView debug = DebugView::None;
    uint32_t shadows = 0; // gpu::LIGHT_* bits: lights that are lit and cast shadows this frame
    bool environment = false; // the scene has an image-based light (PBR shading adds it)
};

// Everything one frame needs: the uniform blocks of interface.h, what is lit, the clear colour.
struct FrameState {
    gpu::CameraBlock camera{};
    gpu::DirectionalBlock directional{};
    gpu::PointLightsBlock points{};
    gpu::SpotBlock spot{};
    gpu::ShadowBlock shadow{}; // meaningful when features.shadows is not 0
    std::optional<ShadowConfig> shadow_config; // map size and bias of the depth passes
    FrameFeatures features;
    glm::vec3 background{0.1f};
    // The model's animated state this frame (scene::Animator); null draws the rest pose.
    const Pose* pose = nullptr;
    float light_cube_size = 0.2f; // edge length of the cubes that mark the point lights
};

// Evaluates camera and lights at time `seconds` for a viewport of the given aspect ratio
// (Vulkan clip space: y down, depth 0..1).
FrameState evaluate_frame(const SceneConfig& config, float seconds, float aspect, DebugView debug);

} // namespace scene
