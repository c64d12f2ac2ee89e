// The viewer's interactive state: orbit / free-fly camera, light toggles, time and view modes,
// driven by GLFW input. Pure state plus a GLFW binding; no Vulkan.
#pragma once
#include <string>

#include <glm/glm.hpp>

#include "scene/scene_config.h"

struct GLFWwindow;

namespace app {

extern const char* const VIEWER_CONTROLS_HELP;

struct ViewerState {
    bool auto_orbit = true; // the scene's own camera orbit until the user takes over
    bool fly = false;       // Tab: free-fly (WASD + mouse look) instead of orbit
    float yaw = 0.0f, pitch = 0.0f, distance = 5.0f;
    glm::vec3 target{0.0f};
    glm::vec3 fly_position{0.0f};
    bool flashlight = true, directional = true, points = true;
    bool shadows = false; // G; starts as the scene says
    bool paused = false;
    double time = 0.0;
    scene::Shading shading = scene::Shading::Phong;
    scene::DebugView debug = scene::DebugView::None;
    bool screenshot_requested = false;
    bool reload_requested = false;        // R: the scene file and model
    bool shader_reload_requested = false; // Ctrl+R: the GLSL sources of --shader-dir

    // Writes this frame's configuration, the scene's with the state applied, into `out`; copy
    // assignment into the same object each frame reuses its storage, so nothing is allocated.
    void apply(const scene::SceneConfig& config, scene::SceneConfig& out) const;
    // Takes over the camera from the configuration's view at the current time.
    void take_camera(const scene::SceneConfig& config);
};

// Installs GLFW callbacks that update `state` (kept as the window's user pointer).
void bind_input(GLFWwindow* window, ViewerState& state, const scene::SceneConfig& config);
// Per-frame continuous input (WASD in fly mode), `dt` seconds since the last frame.
void poll_movement(GLFWwindow* window, ViewerState& state, float dt);

} // namespace app
