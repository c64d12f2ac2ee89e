#include "app/viewer_input.h"

#include <algorithm>
#include <cmath>
#include <iostream>

#include <GLFW/glfw3.h>

#include "scene/eval/frame_state.h"

namespace app {

const char* const VIEWER_CONTROLS_HELP =
    "Viewer controls:\n"
    "  left-drag orbit, scroll zoom, right/middle-drag pan (the camera auto-orbits until you drag)\n"
    "  Tab    free-fly camera: WASD move, mouse look (hold left button), Shift faster\n"
    "  F      flashlight on/off     1 / 2 / 3  directional / point / spot lights\n"
    "  Space  pause/resume time      B  Phong/Blinn/PBR  N  next debug view   O  shadows on/off\n"
    "  P      screenshot PNG         R  reload the scene file     H  this help     Esc  quit\n"
    "  [ / ]  previous / next glTF animation (then all of them, then none)\n"
    "  G      the panel: stats, lights, camera, time, animation, material, shadows, Save scene\n"
    "  drop a .gltf, .glb or .obj file onto the window to open it\n"
    "  Ctrl+R recompile the shaders from --shader-dir (a failed compile keeps the running ones)\n";

namespace {

struct Binding {
    ViewerState* state;
    const scene::SceneConfig* config;
    InputSink* sink = nullptr;
    bool rotating = false, panning = false;
    double last_x = 0, last_y = 0;
};

glm::vec3 orbit_offset(float yaw, float pitch, float distance) {
    return distance *
           glm::vec3(std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch));
}

glm::vec3 fly_forward(const ViewerState& s) {
    return -glm::normalize(orbit_offset(s.yaw, s.pitch, 1.0f));
}

// The Binding of `window`, its state told that an event came.
Binding* event_for(GLFWwindow* window) {
    auto* b = static_cast<Binding*>(glfwGetWindowUserPointer(window));
    b->state->redraw = true;
    return b;
}

void on_key(GLFWwindow* window, int key, int scancode, int action, int mods) {
    auto* b = event_for(window);
    if ((b->sink && b->sink->key(window, key, scancode, action, mods)) || action != GLFW_PRESS)
        return;
    ViewerState& s = *b->state;
    switch (key) {
    case GLFW_KEY_ESCAPE:
        glfwSetWindowShouldClose(window, GLFW_TRUE);
        break;
    case GLFW_KEY_TAB:
        if (s.auto_orbit)
            s.take_camera(*b->config);
        s.fly = !s.fly;
        if (s.fly)
            s.fly_position = s.target + orbit_offset(s.yaw, s.pitch, s.distance);
        else
            s.target = s.fly_position + fly_forward(s) * s.distance;
        break;
    case GLFW_KEY_F:
        s.flashlight = !s.flashlight;
        break;
    case GLFW_KEY_1:
        s.directional = !s.directional;
        break;
    case GLFW_KEY_2:
        s.points = !s.points;
        break;
    case GLFW_KEY_3:
        s.flashlight = !s.flashlight;
        break;
    case GLFW_KEY_O:
        s.shadows = !s.shadows;
        std::cerr << (s.shadows ? "shadows: on\n" : "shadows: off\n");
        break;
    case GLFW_KEY_SPACE:
        s.paused = !s.paused;
        break;
    case GLFW_KEY_B:
        s.shading = static_cast<scene::Shading>((static_cast<int>(s.shading) + 1) % scene::SHADING_COUNT);
        std::cerr << "shading: " << scene::shading_name(s.shading) << "\n";
        break;
    case GLFW_KEY_N:
        s.debug = static_cast<scene::DebugView>((static_cast<int>(s.debug) + 1) % scene::DEBUG_VIEW_COUNT);
        break;
    case GLFW_KEY_P:
        s.screenshot_requested = true;
        break;
    case GLFW_KEY_R:
        (mods & GLFW_MOD_CONTROL ? s.shader_reload_requested : s.reload_requested) = true;
        break;
    case GLFW_KEY_LEFT_BRACKET:
        --s.animation_steps;
        break;
    case GLFW_KEY_RIGHT_BRACKET:
        ++s.animation_steps;
        break;
    case GLFW_KEY_H:
        std::cerr << VIEWER_CONTROLS_HELP;
        break;
    case GLFW_KEY_G:
        s.panel = !s.panel;
        break;
    default:
        break;
    }
}

void on_char(GLFWwindow* window, unsigned int codepoint) {
    auto* b = event_for(window);
    if (b->sink)
        b->sink->character(window, codepoint);
}

void on_drop(GLFWwindow* window, int count, const char** paths) {
    auto* b = event_for(window);
    if (count > 0)
        b->state->dropped = paths[0]; // one model at a time: the first file
}

void on_button(GLFWwindow* window, int button, int action, int mods) {
    auto* b = event_for(window);
    // A release always reaches the viewer, so that a drag started over the scene ends.
    if (b->sink && b->sink->button(window, button, action, mods) && action == GLFW_PRESS)
        return;
    bool pressed = action == GLFW_PRESS;
    if (button == GLFW_MOUSE_BUTTON_LEFT)
        b->rotating = pressed;
    else
        b->panning = pressed;
    if (pressed && b->state->auto_orbit)
        b->state->take_camera(*b->config);
    glfwGetCursorPos(window, &b->last_x, &b->last_y);
}

void on_cursor(GLFWwindow* window, double x, double y) {
    auto* b = event_for(window);
    ViewerState& s = *b->state;
    float dx = float(x - b->last_x), dy = float(y - b->last_y);
    b->last_x = x;
    b->last_y = y;
    if (b->rotating) {
        s.yaw -= dx * 0.005f;
        s.pitch = std::clamp(s.pitch + dy * 0.005f * (s.fly ? -1.0f : 1.0f), -1.5f, 1.5f);
    } else if (b->panning && !s.fly) {
        glm::vec3 forward = -glm::normalize(orbit_offset(s.yaw, s.pitch, 1.0f));
        glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
        glm::vec3 up = glm::cross(right, forward);
        s.target += (-right * dx + up * dy) * (s.distance * 0.0015f);
    }
}

void on_scroll(GLFWwindow* window, double dx, double dy) {
    auto* b = event_for(window);
    if (b->sink && b->sink->scroll(window, dx, dy))
        return;
    if (b->state->auto_orbit)
        b->state->take_camera(*b->config);
    b->state->distance = std::clamp(b->state->distance * std::pow(0.9f, float(dy)), 0.01f, 1.0e5f);
}

// Events that change what is on screen without input: the window was resized, exposed (its pixels
// are gone), restored, focused, or the pointer left or entered it (the panel's hover).
void on_window_size(GLFWwindow* window, int, int) {
    event_for(window);
}
void on_window_flag(GLFWwindow* window, int) {
    event_for(window);
}
void on_refresh(GLFWwindow* window) {
    event_for(window);
}

constexpr int FLY_KEYS[] = {GLFW_KEY_W, GLFW_KEY_A, GLFW_KEY_S, GLFW_KEY_D};

} // namespace

std::optional<KeyPress> parse_key_name(const std::string& name) {
    KeyPress press;
    std::string key = name;
    if (key.rfind("ctrl+", 0) == 0) {
        press.mods = GLFW_MOD_CONTROL;
        key.erase(0, 5);
    }
    if (key.size() == 1 && key[0] >= 'a' && key[0] <= 'z')
        press.key = GLFW_KEY_A + (key[0] - 'a');
    else if (key.size() == 1 && key[0] >= '0' && key[0] <= '9')
        press.key = GLFW_KEY_0 + (key[0] - '0');
    else if (key == "[")
        press.key = GLFW_KEY_LEFT_BRACKET;
    else if (key == "]")
        press.key = GLFW_KEY_RIGHT_BRACKET;
    else if (key == "space")
        press.key = GLFW_KEY_SPACE;
    else if (key == "tab")
        press.key = GLFW_KEY_TAB;
    else if (key == "esc")
        press.key = GLFW_KEY_ESCAPE;
    else
        return std::nullopt;
    return press;
}

void send_key(GLFWwindow* window, KeyPress press) {
    on_key(window, press.key, glfwGetKeyScancode(press.key), GLFW_PRESS, press.mods);
    on_key(window, press.key, glfwGetKeyScancode(press.key), GLFW_RELEASE, press.mods);
}

bool moving(GLFWwindow* window, const ViewerState& s) {
    return s.fly && std::any_of(std::begin(FLY_KEYS), std::end(FLY_KEYS),
                                [window](int key) { return glfwGetKey(window, key) == GLFW_PRESS; });
}

void ViewerState::take_camera(const scene::SceneConfig& config) {
    scene::FrameState frame = scene::evaluate_frame(config, float(time), 1.0f, scene::DebugView::None);
    glm::vec3 eye(frame.camera.position);
    glm::vec3 offset = eye - config.camera.target;
    target = config.camera.target;
    distance = std::max(glm::length(offset), 1e-3f);
    yaw = std::atan2(offset.x, offset.z);
    pitch = std::asin(std::clamp(offset.y / distance, -1.0f, 1.0f));
    auto_orbit = false;
}

void ViewerState::apply(const scene::SceneConfig& config, scene::SceneConfig& c) const {
    c = config;
    if (!auto_orbit) {
        c.camera.orbit.reset();
        c.camera.position = fly ? fly_position : target + orbit_offset(yaw, pitch, distance);
        c.camera.target = fly ? fly_position + fly_forward(*this) : target;
    }
    if (!directional)
        c.directional.reset();
    if (!points)
        c.points.clear();
    if (c.spot)
        c.spot->on = c.spot->on && flashlight;
    c.shading = shading;
    if (!shadows)
        c.shadows.reset();
    else if (!c.shadows)
        c.shadows = scene::ShadowConfig{}; // O on a scene without a shadows block: the defaults
}

void bind_input(GLFWwindow* window, ViewerState& state, const scene::SceneConfig& config, InputSink* sink) {
    static Binding binding; // one window per process
    binding = Binding{&state, &config, sink};
    glfwSetWindowUserPointer(window, &binding);
    glfwSetKeyCallback(window, on_key);
    glfwSetMouseButtonCallback(window, on_button);
    glfwSetCursorPosCallback(window, on_cursor);
    glfwSetScrollCallback(window, on_scroll);
    glfwSetCharCallback(window, on_char);
    glfwSetDropCallback(window, on_drop);
    glfwSetFramebufferSizeCallback(window, on_window_size);
    glfwSetWindowRefreshCallback(window, on_refresh);
    glfwSetWindowFocusCallback(window, on_window_flag);
    glfwSetWindowIconifyCallback(window, on_window_flag);
    glfwSetCursorEnterCallback(window, on_window_flag);
}

void poll_movement(GLFWwindow* window, ViewerState& s, float dt) {
    if (!s.fly)
        return;
    float speed =
        s.distance * 0.5f * dt * (glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ? 4.0f : 1.0f);
    glm::vec3 forward = fly_forward(s);
    glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
    if (glfwGetKey(window, GLFW_KEY_W) == GLFW_PRESS)
        s.fly_position += forward * speed;
    if (glfwGetKey(window, GLFW_KEY_S) == GLFW_PRESS)
        s.fly_position -= forward * speed;
    if (glfwGetKey(window, GLFW_KEY_D) == GLFW_PRESS)
        s.fly_position += right * speed;
    if (glfwGetKey(window, GLFW_KEY_A) == GLFW_PRESS)
        s.fly_position -= right * speed;
}

} // namespace app
