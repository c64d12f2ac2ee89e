// The windowed viewer loop, shared by `view` and `bench --window`.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "app/scene_options.h"

namespace app {

// Automation hooks counted in presented frames: after frame `frame`, resize the window, or act on
// a path (--drop-at, --save-scene-at).
struct ResizeHook {
    uint32_t frame = 0;
    uint32_t width = 0;
    uint32_t height = 0;
    bool operator==(const ResizeHook&) const = default;
};
struct PathHook {
    uint32_t frame = 0;
    std::string path;
    bool operator==(const PathHook&) const = default;
};

struct ViewOptions {
    SceneOptions scene;
    std::string present_mode = "fifo";
    std::optional<uint32_t> frames;            // quit after N presented frames
    std::string screenshot;                    // save the last presented frame here
    std::vector<ResizeHook> resize_at;         // test hook FRAME:WxH: resize the window after that frame
    std::optional<uint32_t> iconify_at;        // test hook: minimise after that frame, restore 0.5 s later
    std::optional<uint32_t> reload_shaders_at; // test hook: Ctrl+R after that frame
    std::optional<uint32_t> cycle_every;       // soak hook: every N frames the next of resize, minimise,
                                               // R, Ctrl+R and P
    bool panel = true;                         // start with the panel shown (G toggles it)
    std::vector<PathHook> drop_at;             // test hook FRAME:PATH: as if PATH were dropped after that frame
    std::optional<uint32_t> panel_edits_at;    // test hook: the panel's test edits after that frame
    std::vector<PathHook> save_scene_at;       // test hook FRAME:PATH: "Save scene" to PATH after that frame
    std::vector<std::string> key_at;           // test hook SECONDS:KEY: KEY typed that long after the first frame
    std::optional<double> quit_after;          // test hook: close as Esc does that long after the first frame
    bool paused = false;                       // start with time frozen at --time (Space releases it)
    std::string shader_dir;                    // GLSL sources for Ctrl+R (e.g. the checkout's shaders_glsl)
};

// What `bench --window` reads back from a viewer run.
struct ViewerStats {
    std::string device;
    std::string driver;
    uint32_t samples = 1;
    // Time from each present to the next, as the viewer runs (frames in flight, no draining): the
    // frame period a user sees, which an fps counter inverts.
    std::vector<double> frame_ms;
    // GPU time of each frame from timestamp queries, where the queue has them (none otherwise).
    std::vector<double> gpu_ms;
    // GPU time of the panel's own rendering in each frame that showed it (timestamps around it).
    std::vector<double> panel_gpu_ms;
    // CPU time (the viewer's thread) of building the panel (ImGui) and recording its drawing, in
    // each frame that showed it.
    std::vector<double> panel_cpu_ms;
};

// Runs the viewer (app/viewer.cpp) on `scene`, loaded from options.scene, until the window closes or
// `frames` are presented; returns the exit code. With `stats`, records each frame period and GPU time.
int run_viewer(const ViewOptions& options, LoadedScene scene, ViewerStats* stats = nullptr);

} // namespace app
