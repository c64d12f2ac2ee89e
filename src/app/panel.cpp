#include "app/panel.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>

#include "app/memory_report.h"
#include "base/srgb.h"

namespace app {
namespace {

constexpr size_t GRAPH_FRAMES = 120;
constexpr float PANEL_WIDTH = 340.0f;

// An empty graph too (the GPU's first frames, a queue without timestamps), so the panel keeps its
// height when values arrive: an auto-resizing window takes its size from the frame before.
void plot(const char* label, const std::deque<float>& values) {
    std::vector<float> samples(values.begin(), values.end());
    char overlay[64];
    if (samples.empty())
        std::snprintf(overlay, sizeof(overlay), "%s: none", label);
    else
        std::snprintf(overlay, sizeof(overlay), "%s %.2f ms", label, double(samples.back()));
    const float top = samples.empty() ? 1.0f : *std::max_element(samples.begin(), samples.end()) * 1.2f;
    ImGui::PlotLines("##plot", samples.data(), int(samples.size()), 0, overlay, 0.0f, std::max(1.0f, top),
                     ImVec2(0, 48));
}

void stats_section(PanelContext& c) {
    ImGui::PushID("frame");
    plot("frame (CPU)", c.stats.frame_ms);
    ImGui::PopID();
    ImGui::PushID("gpu");
    plot("GPU", c.stats.gpu_ms);
    ImGui::PopID();
    ImGui::TextWrapped("%s", c.stats.device.c_str());
    ImGui::TextWrapped("driver %s, %u sample(s)", c.stats.driver.c_str(), c.stats.samples);
    size_t triangles = 0;
    for (const scene::Draw& draw : c.model.draws)
        triangles += c.model.primitives[draw.primitive].index_count / 3;
    ImGui::Text("%zu triangles, %zu draws, %zu materials, %zu images", triangles, c.model.draws.size(),
                c.model.materials.size(), c.model.images.size());
    ProcessMemory memory = process_memory();
    ImGui::Text("memory %.1f MiB (peak %.1f MiB)", double(memory.rss_kib) / 1024.0, double(memory.peak_kib) / 1024.0);
}

void colours(scene::DirectionalConfig& light) {
    ImGui::ColorEdit3("ambient", &light.ambient.x, ImGuiColorEditFlags_Float);
    ImGui::ColorEdit3("diffuse", &light.diffuse.x, ImGuiColorEditFlags_Float);
    ImGui::ColorEdit3("specular", &light.specular.x, ImGuiColorEditFlags_Float);
}

template <class Light> void colours(Light& light) {
    ImGui::ColorEdit3("ambient", &light.ambient.x, ImGuiColorEditFlags_Float);
    ImGui::ColorEdit3("diffuse", &light.diffuse.x, ImGuiColorEditFlags_Float);
    ImGui::ColorEdit3("specular", &light.specular.x, ImGuiColorEditFlags_Float);
    ImGui::DragFloat("constant", &light.attenuation.constant, 0.01f, 0.0f, 10.0f);
    ImGui::DragFloat("linear", &light.attenuation.linear, 0.001f, 0.0f, 10.0f, "%.4f");
    ImGui::DragFloat("quadratic", &light.attenuation.quadratic, 0.0001f, 0.0f, 10.0f, "%.5f");
}

void lights_section(PanelContext& c) {
    if (c.config.directional) {
        ImGui::PushID("dir");
        ImGui::Checkbox("directional", &c.state.directional);
        ImGui::DragFloat3("direction", &c.config.directional->direction.x, 0.01f);
        colours(*c.config.directional);
        ImGui::PopID();
    }
    if (!c.config.points.empty()) {
        ImGui::Separator();
        ImGui::Checkbox("point lights", &c.state.points);
    }
    for (size_t i = 0; i < c.config.points.size(); ++i) {
        scene::PointConfig& point = c.config.points[i];
        ImGui::PushID(int(i));
        if (ImGui::TreeNode("point", "point %zu", i)) {
            if (point.orbit) {
                ImGui::DragFloat("orbit radius", &point.orbit->radius, 0.01f, 0.001f, 1.0e4f);
                ImGui::DragFloat("orbit height", &point.orbit->height, 0.01f);
                ImGui::DragFloat("orbit speed", &point.orbit->speed, 0.01f);
            } else {
                ImGui::DragFloat3("position", &point.position.x, 0.01f);
            }
            colours(point);
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
    if (c.config.spot) {
        ImGui::Separator();
        ImGui::PushID("spot");
        scene::SpotConfig& spot = *c.config.spot;
        ImGui::Checkbox("flashlight", &c.state.flashlight);
        ImGui::SliderFloat("inner deg", &spot.cutoff_deg, 0.0f, 89.0f);
        ImGui::SliderFloat("outer deg", &spot.outer_cutoff_deg, spot.cutoff_deg, 90.0f);
        colours(spot);
        ImGui::PopID();
    }
    ImGui::Separator();
    ImGui::Checkbox("light cubes", &c.config.light_cubes);
    ImGui::ColorEdit3("background", &c.config.background.x, ImGuiColorEditFlags_Float);
}

void camera_section(PanelContext& c) {
    ImGui::SliderFloat("fov deg", &c.config.camera.fov_deg, 5.0f, 120.0f);
    if (ImGui::Button("reset")) {
        c.config.camera = c.loaded.camera;
        c.state.auto_orbit = true;
        c.state.fly = false;
    }
    for (uint32_t i = 0; i < c.model.cameras.size(); ++i) {
        ImGui::SameLine();
        ImGui::PushID(int(i));
        if (ImGui::Button(c.model.cameras[i].name.empty() ? "camera" : c.model.cameras[i].name.c_str())) {
            scene::use_model_camera(c.config, c.model, i);
            c.state.auto_orbit = true; // the configuration's camera, not the user's
            c.state.fly = false;
        }
        ImGui::PopID();
    }
}

void time_section(PanelContext& c) {
    if (ImGui::Button(c.state.paused ? "play" : "pause"))
        c.state.paused = !c.state.paused;
    ImGui::SameLine();
    float time = float(c.state.time);
    if (ImGui::DragFloat("time s", &time, 0.01f))
        c.state.time = time;
    ImGui::SliderFloat("speed", &c.state.time_speed, -4.0f, 4.0f);
}

// The model's animations in the order `[` / `]` step through them: each one, all of them (when
// there are several), none.
void animation_section(PanelContext& c) {
    const scene::Rig& rig = c.model.rig;
    std::vector<std::vector<uint32_t>> choices;
    for (uint32_t i = 0; i < rig.animations.size(); ++i)
        choices.push_back({i});
    if (rig.animations.size() > 1)
        choices.push_back(scene::select_animations(rig, "all"));
    choices.push_back({});
    const std::vector<uint32_t>& selected = c.animator.selected();
    if (ImGui::BeginCombo("animation", scene::selection_name(rig, selected).c_str())) {
        for (size_t i = 0; i < choices.size(); ++i) {
            ImGui::PushID(int(i));
            if (ImGui::Selectable(scene::selection_name(rig, choices[i]).c_str(), choices[i] == selected))
                c.animator.select(choices[i]);
            ImGui::PopID();
        }
        ImGui::EndCombo();
    }
    if (selected.size() == 1)
        ImGui::Text("%.2f s of %.2f s", animation_clock(rig, selected, c.state.time),
                    double(rig.animations[selected[0]].duration));
    else
        ImGui::Text("scene time %.2f s", c.state.time);
}

bool has_animations(const PanelContext& c) { return !c.model.rig.animations.empty(); }

// The lights that can cast (scene::ShadowConfig's switches); a new kind of shadow adds a line.
struct ShadowCaster {
    const char* label;
    bool scene::ShadowConfig::*casts;
};
const ShadowCaster SHADOW_CASTERS[] = {
    {"directional casts", &scene::ShadowConfig::directional},
    {"flashlight casts", &scene::ShadowConfig::spot},
};
constexpr uint32_t SHADOW_MAP_SIZES[] = {256, 512, 1024, 2048, 4096, 8192};

void shadows_section(PanelContext& c) {
    ImGui::Checkbox("shadows (O)", &c.state.shadows);
    if (!c.state.shadows)
        return;
    if (!c.config.shadows)
        c.config.shadows = scene::ShadowConfig{}; // what O gives a scene without a shadows block
    scene::ShadowConfig& shadows = *c.config.shadows;
    for (const ShadowCaster& caster : SHADOW_CASTERS)
        ImGui::Checkbox(caster.label, &(shadows.*caster.casts));
    // Changing the size makes new maps (the renderer waits for the frames in flight).
    if (ImGui::BeginCombo("map size", std::to_string(shadows.map_size).c_str())) {
        for (uint32_t size : SHADOW_MAP_SIZES) {
            if (ImGui::Selectable(std::to_string(size).c_str(), size == shadows.map_size))
                shadows.map_size = size;
        }
        ImGui::EndCombo();
    }
    ImGui::SliderFloat("filter radius", &shadows.filter_radius, 0.0f, scene::MAX_SHADOW_FILTER_RADIUS,
                       "%.2f texels");
    ImGui::SliderFloat("bias", &shadows.bias, 0.0f, 8.0f, "%.2f texels");
    ImGui::SliderFloat("normal offset", &shadows.normal_offset, 0.0f, 8.0f, "%.2f texels");
}

void material_section(PanelContext& c) {
    bool override_on = c.config.shininess.has_value();
    if (ImGui::Checkbox("shininess override", &override_on)) {
        c.config.shininess = override_on ? std::optional<float>(32.0f) : std::nullopt;
        c.requests.update_materials = true;
    }
    if (c.config.shininess) {
        ImGui::SliderFloat("shininess", &*c.config.shininess, 1.0f, 1024.0f, "%.1f", ImGuiSliderFlags_Logarithmic);
        if (ImGui::IsItemDeactivatedAfterEdit()) // uploaded once the slider is let go
            c.requests.update_materials = true;
    }
    int shading = static_cast<int>(c.state.shading);
    if (ImGui::Combo("shading", &shading, "Phong\0Blinn\0PBR\0"))
        c.state.shading = static_cast<scene::Shading>(shading);
    int view = static_cast<int>(c.state.debug);
    if (ImGui::Combo("debug view", &view, "none\0normals\0tangents\0uv\0diffuse\0specular\0lighting\0"))
        c.state.debug = static_cast<scene::DebugView>(view);
}

void save_section(PanelContext& c) {
    static std::array<char, 512> path = {"vkphong-scene.json"};
    ImGui::InputText("file", path.data(), path.size());
    if (ImGui::Button("Save scene"))
        c.requests.save = std::string(path.data());
    ImGui::TextWrapped("then: vkphong render --scene %s --time %.3f", path.data(), c.state.time);
}

struct Section {
    const char* title;
    void (*draw)(PanelContext&);
    bool open;                                    // at start
    bool (*shown)(const PanelContext&) = nullptr; // null: always
};

// The panel's sections, top to bottom. A feature with its own knobs adds a line here.
const Section SECTIONS[] = {
    {"Stats", stats_section, true},
    {"Lights", lights_section, false},
    {"Camera", camera_section, false},
    {"Time", time_section, false},
    {"Animation", animation_section, false, has_animations},
    {"Material", material_section, false},
    {"Shadows", shadows_section, false},
    {"Save scene", save_section, false},
};

// The window's background made opaque, and the translucent colours ImGui draws straight onto it
// blended with it here, in linear light as the sRGB target blends: those rectangles are then opaque,
// so the renderer clears them rather than shading them (panel_clears.h), and they look as before.
void make_backgrounds_opaque(ImGuiStyle& style) {
    ImVec4& window = style.Colors[ImGuiCol_WindowBg];
    window.w = 1.0f;
    for (ImGuiCol name : {ImGuiCol_FrameBg, ImGuiCol_FrameBgHovered, ImGuiCol_FrameBgActive, ImGuiCol_Header,
                          ImGuiCol_HeaderHovered, ImGuiCol_HeaderActive, ImGuiCol_Button, ImGuiCol_ButtonHovered,
                          ImGuiCol_ButtonActive}) {
        ImVec4& top = style.Colors[name];
        auto over_window = [&](float top_channel, float window_channel) {
            return float(base::linear_to_srgb(base::srgb_to_linear(top_channel) * top.w +
                                              base::srgb_to_linear(window_channel) * (1.0f - top.w)));
        };
        top = ImVec4(over_window(top.x, window.x), over_window(top.y, window.y), over_window(top.z, window.z), 1.0f);
    }
}

} // namespace

void apply_panel_test_edits(PanelContext& c) {
    if (c.config.directional) {
        c.config.directional->diffuse = {0.9f, 0.5f, 0.2f};
        c.config.directional->direction = {0.4f, -1.0f, -0.2f};
    }
    for (scene::PointConfig& point : c.config.points) {
        point.diffuse = {0.2f, 0.4f, 1.0f};
        point.attenuation.linear *= 0.5f;
        if (point.orbit)
            point.orbit->speed = 2.0f;
    }
    if (c.config.spot) {
        c.config.spot->cutoff_deg = 20.0f;
        c.config.spot->outer_cutoff_deg = 28.0f;
    }
    if (c.config.shadows) {
        c.config.shadows->map_size = 1024;
        c.config.shadows->filter_radius = 2.0f;
    }
    c.config.background = {0.2f, 0.15f, 0.1f};
    c.config.shininess = 8.0f;
    c.requests.update_materials = true;
    c.state.shading = scene::Shading::Blinn;
}

double animation_clock(const scene::Rig& rig, const std::vector<uint32_t>& selected, double seconds) {
    return selected.size() == 1 ? scene::clip_time(seconds, rig.animations[selected[0]].duration) : seconds;
}

void PanelStats::add_frame(float ms, std::optional<double> gpu) {
    frame_ms.push_back(ms);
    if (frame_ms.size() > GRAPH_FRAMES)
        frame_ms.pop_front();
    if (gpu) {
        gpu_ms.push_back(float(*gpu));
        if (gpu_ms.size() > GRAPH_FRAMES)
            gpu_ms.pop_front();
    }
}

Panel::ImGuiSession::ImGuiSession(GLFWwindow* window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr; // the layout is the same every start; no imgui.ini next to the model
    // The viewer draws only when something changed: a blinking text cursor would need frames of its own.
    ImGui::GetIO().ConfigInputTextCursorBlink = false;
    ImGui::StyleColorsDark();
    make_backgrounds_opaque(ImGui::GetStyle());
    // The viewer forwards its GLFW callbacks (InputSink), so the backend installs none of its own.
    ImGui_ImplGlfw_InitForVulkan(window, false);
}

Panel::ImGuiSession::~ImGuiSession() {
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

Panel::Panel(GLFWwindow* window, const vk::Context& context, vk::PipelineCache& cache, VkFormat color_format)
    : session_(window), renderer_(context, cache, color_format) {}

Panel::~Panel() = default;

void Panel::build(PanelContext& context) {
    ImGui_ImplGlfw_NewFrame();
    if (!laid_out_) {
        // ImGui hides an auto-resizing window on its first frame and sizes it from the frame
        // before: one unseen layout first, so the first frame drawn shows the whole panel.
        lay_out(context);
        ImGui::EndFrame();
        laid_out_ = true;
    }
    lay_out(context);
    ImGui::Render();
    built_ = true;
}

void Panel::lay_out(PanelContext& context) {
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_Always);
    ImGui::SetNextWindowSizeConstraints(ImVec2(PANEL_WIDTH, 0), ImVec2(PANEL_WIDTH, ImGui::GetIO().DisplaySize.y - 16));
    ImGui::Begin("vkphong (G hides)", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove);
    if (!context.stats.error.empty())
        ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.4f, 1.0f), "%s", context.stats.error.c_str());
    for (const Section& section : SECTIONS) {
        if (section.shown && !section.shown(context))
            continue;
        if (ImGui::CollapsingHeader(section.title, section.open ? ImGuiTreeNodeFlags_DefaultOpen : 0))
            section.draw(context);
    }
    // In the framebuffer's pixels, as the screenshot has them (more than the window's points on a
    // HiDPI screen).
    const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
    const ImVec2 position = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    rectangle_ = {{int32_t(position.x * scale.x), int32_t(position.y * scale.y)},
                  {uint32_t((size.x + 1.0f) * scale.x), uint32_t((size.y + 1.0f) * scale.y)}};
    ImGui::End();
}

void Panel::record(VkCommandBuffer cmd, uint32_t slot, VkImage image, VkImageView view, VkExtent2D extent) {
    if (built_)
        renderer_.record(cmd, slot, image, view, extent, *ImGui::GetDrawData());
    built_ = false;
}

bool Panel::key(GLFWwindow* window, int key, int scancode, int action, int mods) {
    ImGui_ImplGlfw_KeyCallback(window, key, scancode, action, mods);
    return ImGui::GetIO().WantCaptureKeyboard;
}

bool Panel::character(GLFWwindow* window, unsigned int codepoint) {
    ImGui_ImplGlfw_CharCallback(window, codepoint);
    return ImGui::GetIO().WantCaptureKeyboard;
}

bool Panel::button(GLFWwindow* window, int button, int action, int mods) {
    ImGui_ImplGlfw_MouseButtonCallback(window, button, action, mods);
    return ImGui::GetIO().WantCaptureMouse;
}

bool Panel::scroll(GLFWwindow* window, double dx, double dy) {
    ImGui_ImplGlfw_ScrollCallback(window, dx, dy);
    return ImGui::GetIO().WantCaptureMouse;
}

} // namespace app
