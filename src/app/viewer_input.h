// The viewer's interactive state: orbit / free-fly camera, light toggles, time and view modes,
// driven by GLFW input. Pure state plus a GLFW binding; no Vulkan.
#pragma once
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "scene/config/scene_config.h"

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
    bool panel = true;       // G: the panel (app/panel.h)
    float time_speed = 1.0f; // scene seconds per second while time runs
    std::string dropped;     // a file dropped onto the window, to open as the model
    bool screenshot_requested = false;
    bool reload_requested = false;        // R: the scene file and model
    bool shader_reload_requested = false; // Ctrl+R: the GLSL sources of --shader-dir
    int animation_steps = 0;              // ] adds one, [ takes one: the viewer moves its animation choice
    // Set by every window event (input, resize, expose, focus, drop) and taken by the viewer: the
    // picture may have changed, so it draws again even with nothing moving.
    bool redraw = true;

    // Writes this frame's configuration, the scene's with the state applied, into `out`; copy
    // assignment into the same object each frame reuses its storage, so nothing is allocated.
    void apply(const scene::SceneConfig& config, scene::SceneConfig& out) const;
    // Takes over the camera from the configuration's view at the current time.
    void take_camera(const scene::SceneConfig& config);
};

// What sees input before the viewer's own controls (the panel): each call returns true when it
// used the event, which the viewer then ignores.
class InputSink {
public:
    virtual ~InputSink() = default;
    virtual bool key(GLFWwindow* window, int key, int scancode, int action, int mods) = 0;
    virtual bool character(GLFWwindow* window, unsigned int codepoint) = 0;
    virtual bool button(GLFWwindow* window, int button, int action, int mods) = 0;
    virtual bool scroll(GLFWwindow* window, double dx, double dy) = 0;
};

// A key as the --key-at hook names it: a letter, a digit, `[`, `]`, `space`, `tab` or `esc`, after
// an optional `ctrl+`.
struct KeyPress {
    int key = 0;
    int mods = 0;
};
std::optional<KeyPress> parse_key_name(const std::string& name);

// Installs GLFW callbacks that update `state` (kept as the window's user pointer), after `sink`
// where there is one.
void bind_input(GLFWwindow* window, ViewerState& state, const scene::SceneConfig& config,
                InputSink* sink = nullptr);
// A press and release of `key` through the callbacks bind_input installed, as if it were typed.
void send_key(GLFWwindow* window, KeyPress key);
// Whether continuous input is held: a movement key in fly mode, which moves the camera every frame.
bool moving(GLFWwindow* window, const ViewerState& state);
// Per-frame continuous input (WASD in fly mode), `dt` seconds since the last frame.
void poll_movement(GLFWwindow* window, ViewerState& state, float dt);

} // namespace app
