// The scene options shared by render, view and bench (docs/command-line.md), and turning them into
// a loaded model plus the scene configuration they describe.
#pragma once
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "app/cli_fwd.h"
#include <vulkan/vulkan.h>

#include "image/hdr_file.h"
#include "scene/import/model_loader.h"
#include "scene/model.h"
#include "scene/eval/frame_state.h"
#include "scene/config/scene_config.h"
#include "vk/context.h"

namespace app {

struct SceneOptions {
    std::string model; // empty: the scene file's model, else the built-in default scene
    std::string output;
    std::string size = "1280x720";
    double time = 0.0;
    uint32_t frames = 1;
    double fps = 30.0;
    std::string scene_file;
    std::string lights;
    std::string shading;
    std::string environment; // --environment FILE.hdr
    std::string debug;
    std::string shadows; // on | off | kinds ("dir,spot"); empty: as the scene file says
    std::optional<uint32_t> camera;
    std::string animation; // --animation N|NAME|all|none; empty: the first animation
    bool recompute_tangents = false;
    bool allow_external_uris = false;
    bool any_shading = false; // the viewer: the shading can change after loading, so every map is read
    std::string device;
    bool validation = false;
    bool verbose = false;
    uint32_t memory_budget_mib = 0; // 0: no limit
    uint32_t samples = 0;           // MSAA samples per pixel; 0: the command's default
};

// Adds the shared options to a subcommand; `with_output` adds -o/--output and --frames/--fps.
void add_scene_options(CLI::App& command, SceneOptions& options, bool with_output);
// The device options among them (--device, --validation, --memory-budget, -v): batch's own.
void add_device_options(CLI::App& command, SceneOptions& options);

struct LoadedScene {
    scene::Model model;
    scene::SceneConfig config;
    scene::DebugView debug = scene::DebugView::None;
    VkExtent2D size{1280, 720};
    uint32_t samples = 0; // --samples; 0: the command's default (sample_count)
    scene::LoadTimings load_timings;
    std::vector<uint32_t> animations; // the model's animations that play (--animation)
    image::HdrImage environment; // config.environment's pixels where PBR shading can run; else empty

    // The features of this scene's frames as the options set it up (lights, shading, debug
    // view): what the renderer creates its pipelines for before the first frame.
    scene::FrameFeatures expected_features() const {
        return scene::evaluate_frame(config, 0.0f, 1.0f, debug).features;
    }
};

// Parses the scene file and options, loads the model and fits the scene to it. Warnings go to
// stderr; throws base::InputError on bad input.
LoadedScene load_scene(const SceneOptions& options);

// Where load_scene gets the model from: scene::load_model (which prints the warnings), or (batch)
// the model a job before already loaded.
using ModelSource =
    std::function<scene::Model(const std::filesystem::path&, const scene::LoadOptions&, scene::LoadTimings*)>;
LoadedScene load_scene(const SceneOptions& options, const ModelSource& source);

// The MSAA sample count to render with: `requested` (--samples) when the device supports it, else
// base::InputError naming the counts it does support; with none requested, the largest supported
// count up to `preferred` (1 headless, so the goldens stay single-sampled; 4 in the viewer).
VkSampleCountFlagBits sample_count(const vk::Context& context, uint32_t requested, uint32_t preferred);

// Context options for the shared flags (--device, --validation or VKPHONG_VALIDATION=1, --verbose);
// validation messages are counted in validation_message_count().
vk::ContextOptions context_options(const SceneOptions& options);

// The validation messages seen in this process: kept beyond the context that saw them, so that a
// command that fails with a Vulkan error still reports them.
std::atomic<uint32_t>& validation_message_count();

// Prints "error: the validation layer reported N message(s)" when it reported any; returns
// whether it did.
bool report_validation_messages();

// What a command that finished its work returns: EXIT_VALIDATION (with that line) when the
// validation layer reported anything, else EXIT_OK.
int exit_code_after_validation();

} // namespace app
