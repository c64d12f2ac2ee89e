// The viewer's panel (Dear ImGui 1.86 with its GLFW backend from libimgui-dev; app/panel_renderer.h
// draws it): stats, lights, camera, time, animation, material, shadows and "Save scene". Each section is one function
// in panel.cpp, listed in its SECTIONS table; a feature adds its own section there.
#pragma once
#include <deque>
#include <memory>
#include <optional>
#include <string>

#include <vulkan/vulkan.h>

#include "app/panel_renderer.h"
#include "app/viewer_input.h"
#include "scene/animation.h"
#include "scene/model.h"
#include "scene/config/scene_config.h"
#include "vk/context.h"
#include "vk/pipeline.h"

namespace app {

// What the panel shows besides the scene: the viewer fills it in.
struct PanelStats {
    std::string device, driver;
    uint32_t samples = 1;
    std::deque<float> frame_ms; // the last frames' periods, oldest first
    std::deque<float> gpu_ms;   // their GPU times, where the queue has timestamps
    std::string error;          // the last failed load (a dropped file), shown until the next succeeds
    void add_frame(float ms, std::optional<double> gpu);
};

// What the viewer does for the panel after the frame it was asked in.
struct PanelRequests {
    bool update_materials = false;   // the shininess override changed: rewrite the materials' blocks
    std::optional<std::string> save;  // write the scene file here
};

// Everything a section reads or edits. `config` is the live scene (its lights, camera and material
// are edited in place); `loaded` is the scene as loaded, which Reset returns to.
struct PanelContext {
    ViewerState& state;
    scene::SceneConfig& config;
    const scene::SceneConfig& loaded;
    const scene::Model& model;
    const PanelStats& stats;
    PanelRequests& requests;
    scene::Animator& animator; // which of the model's animations play (as `[` / `]` choose)
};

// The clock a choice of animations shows (the panel, the window title): the one animation
// playing shows its own looping clock; "all" and "none" the scene's time.
double animation_clock(const scene::Rig& rig, const std::vector<uint32_t>& selected, double seconds);

// The viewer's --panel-edits-at test hook: changes lights, attenuation, the spot cone, shading,
// the shadow maps' size and filter and the shininess override through `context`, as the panel's
// widgets would.
void apply_panel_test_edits(PanelContext& context);

class Panel : public InputSink {
public:
    // The panel is drawn into the frame's resolved image, of `color_format`.
    Panel(GLFWwindow* window, const vk::Context& context, vk::PipelineCache& cache, VkFormat color_format);
    ~Panel() override;
    Panel(const Panel&) = delete;
    Panel& operator=(const Panel&) = delete;

    // Builds this frame's panel (ImGui's new frame, the sections, its draw data).
    void build(PanelContext& context);
    // Records the draw data built last over the frame in `image` (PanelRenderer::record).
    void record(VkCommandBuffer cmd, uint32_t slot, VkImage image, VkImageView view, VkExtent2D extent);
    // The panel window's rectangle in pixels, as last built: x, y, width, height.
    VkRect2D rectangle() const { return rectangle_; }

    bool key(GLFWwindow* window, int key, int scancode, int action, int mods) override;
    bool character(GLFWwindow* window, unsigned int codepoint) override;
    bool button(GLFWwindow* window, int button, int action, int mods) override;
    bool scroll(GLFWwindow* window, double dx, double dy) override;

private:
    // ImGui's global context and GLFW backend, made first and shut down last.
    struct ImGuiSession {
        explicit ImGuiSession(GLFWwindow* window);
        ~ImGuiSession();
    };
    // One ImGui frame of the panel's window and sections, up to ImGui::End.
    void lay_out(PanelContext& context);

    ImGuiSession session_;
    PanelRenderer renderer_;
    VkRect2D rectangle_{};
    bool built_ = false;
    bool laid_out_ = false; // the first build's unseen layout is done
};

} // namespace app
