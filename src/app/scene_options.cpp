#include "app/scene_options.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <optional>

#include <CLI/CLI.hpp>

#include "app/assets.h"
#include "app/exit_codes.h"
#include "app/option_values.h"
#include "base/input_error.h"
#include "render/attachments.h"

namespace app {
namespace {

// CLI::Range lets NaN through (every comparison with it is false), so finiteness is checked first.
const CLI::Validator finite_number(
    [](std::string& text) {
        double value = 0;
        return CLI::detail::lexical_cast(text, value) && std::isfinite(value)
                   ? std::string()
                   : std::string("must be a finite number");
    },
    "FINITE");

// CLI11's check for a value that `parse` (one of option_values.h) throws base::InputError for:
// the message less its "--name: ", which CLI11 adds itself. `shown` is what --help, the man page
// and the bash completion offer.
template <typename Parse> CLI::Validator input_check(Parse parse, const std::string& shown) {
    return CLI::Validator(
        [parse](std::string& value) {
            try {
                parse(value);
                return std::string();
            } catch (const base::InputError& e) {
                const std::string message = e.what();
                return message.substr(message.find(": ") + 2);
            }
        },
        shown);
}

} // namespace

void add_scene_options(CLI::App& command, SceneOptions& options, bool with_output) {
    command.add_option("model", options.model, "glTF 2.0 model (.gltf or .glb) or OBJ model (.obj); default: the built-in scene");
    if (with_output) {
        command.add_option("-o,--output", options.output,
                           "PNG to write; with --frames N a pattern such as out_%04d.png; - for raw RGBA frames on stdout");
        command.add_option("--frames", options.frames, "render a sequence of N frames starting at --time")
            ->check(CLI::Range(1u, 1000000u));
        command.add_option("--fps", options.fps, "frames per second of the sequence")
            ->check(finite_number)
            ->check(CLI::Range(0.001, 10000.0));
    }
    command.add_option("--size", options.size, "WxH target size (default 1280x720)");
    command.add_option("--time", options.time, "scene time in seconds; drives the orbits (default 0)")
        ->check(finite_number)
        ->check(CLI::Range(-1.0e6, 1.0e6));
    command.add_option("--scene", options.scene_file,
                       "scene file (JSON v1): camera, lights, material overrides");
    command.add_option("--lights", options.lights,
                       "enable only these light kinds: dir, point, spot (e.g. dir,spot)");
    command
        .add_option("--shading", options.shading,
                    "phong (default, as the original), blinn, or pbr (glTF's metallic-roughness BRDF)")
        ->check(CLI::IsMember({"phong", "blinn", "pbr"}));
    command.add_option("--environment", options.environment,
                       "equirectangular Radiance .hdr image: the image-based light of --shading pbr");
    command.add_option("--debug", options.debug, "debug view (a colour per fragment, docs/command-line.md)")
        ->check(input_check(parse_debug_view, debug_view_names()));
    command.add_option("--shadows", options.shadows,
                       "on (every light casts) | off | the kinds that cast, e.g. dir,spot (default: as the "
                       "scene file's shadows block says; the built-in scene has one)")
        ->check(input_check(check_shadow_choice, "{on,off,dir,spot,point}"));
    command.add_option("--camera", options.camera, "view through the model's glTF camera N");
    command.add_option("--animation", options.animation,
                       "which glTF animations play on the scene clock: an index, a name, all or none "
                       "(default: the first, looping over its duration)");
    command.add_flag("--recompute-tangents", options.recompute_tangents,
                     "ignore TANGENT attributes in the file and generate tangents");
    command.add_flag("--allow-external-uris", options.allow_external_uris,
                     "let the model reference files outside its own folder");
    add_device_options(command, options);
}

void add_device_options(CLI::App& command, SceneOptions& options) {
    command.add_option("--device", options.device, "physical device: index, or a substring of its name");
    command.add_flag("--validation", options.validation,
                     "enable the Khronos validation layer (also VKPHONG_VALIDATION=1); any message makes the "
                     "command exit 3 after finishing its work");
    command
        .add_option(
            "--memory-budget", options.memory_budget_mib,
            "MiB of device memory vkphong may use; beyond it a Vulkan failure, exit 4 (default: no limit)")
        ->check(CLI::Range(1u, 1u << 20));
    command.add_option("--samples", options.samples,
                       "MSAA samples per pixel: 1, 2, 4 or 8 (default 1 headless, 4 in the viewer where "
                       "the device supports it)")
        ->check(CLI::IsMember({1u, 2u, 4u, 8u}));
    command.add_flag("-v,--verbose", options.verbose,
                     "say which device was chosen and why, and time the stages");
}

LoadedScene load_scene(const SceneOptions& options) {
    return load_scene(options, [](const std::filesystem::path& path, const scene::LoadOptions& load,
                                  scene::LoadTimings* timings) { return scene::load_model(path, load, timings); });
}

LoadedScene load_scene(const SceneOptions& options, const ModelSource& source) {
    LoadedScene loaded;
    loaded.size = parse_size(options.size);
    loaded.samples = options.samples;
    // With neither a model nor a scene file, the built-in scene comes with its own scene file.
    std::filesystem::path scene_file = options.scene_file;
    if (scene_file.empty() && options.model.empty())
        scene_file = default_scene_path();
    loaded.config = scene_file.empty() ? scene::default_scene_config() : scene::parse_scene_file(scene_file);
    if (!options.debug.empty())
        loaded.debug = parse_debug_view(options.debug);

    std::filesystem::path model_path = options.model;
    if (model_path.empty())
        model_path = loaded.config.model;
    if (model_path.empty())
        model_path = default_model_path();

    scene::LoadOptions load_options;
    load_options.recompute_tangents = options.recompute_tangents;
    load_options.allow_external_uris = options.allow_external_uris;
    const scene::Shading shading =
        options.shading.empty() ? loaded.config.shading : *scene::parse_shading_name(options.shading);
    load_options.pbr_maps = options.any_shading || shading == scene::Shading::Pbr;
    loaded.model = source(model_path, load_options, &loaded.load_timings);

    loaded.animations = scene::select_animations(loaded.model.rig, options.animation);

    // Command-line options win over the scene file.
    const scene::Bounds framed = scene::animated_bounds(loaded.model, loaded.animations);
    scene::fit_to_model(loaded.config, loaded.model, &framed);
    if (options.camera)
        scene::use_model_camera(loaded.config, loaded.model, *options.camera);
    if (!options.lights.empty())
        scene::apply_light_filter(loaded.config, options.lights);
    loaded.config.shading = shading; // --shading's validator checked the name
    if (!options.environment.empty())
        loaded.config.environment = options.environment;
    // Only PBR shading reads it: a Phong or Blinn run neither decodes nor preprocesses it.
    if (!loaded.config.environment.empty() && load_options.pbr_maps)
        loaded.environment = image::read_hdr(loaded.config.environment);
    if (!options.shadows.empty())
        scene::apply_shadow_choice(loaded.config, options.shadows);
    return loaded;
}

VkSampleCountFlagBits sample_count(const vk::Context& context, uint32_t requested, uint32_t preferred) {
    VkSampleCountFlags supported = render::supported_sample_counts(context);
    if (requested == 0) {
        uint32_t count = preferred;
        while (count > 1 && !(supported & count))
            count /= 2;
        return static_cast<VkSampleCountFlagBits>(count);
    }
    if (supported & requested)
        return static_cast<VkSampleCountFlagBits>(requested);
    std::string counts;
    for (uint32_t count = 1; count <= 64; count *= 2) {
        if (supported & count)
            counts += (counts.empty() ? "" : ", ") + std::to_string(count);
    }
    throw base::InputError("--samples " + std::to_string(requested) + ": " + context.properties.deviceName +
                           " supports " + counts);
}

std::atomic<uint32_t>& validation_message_count() {
    static std::atomic<uint32_t> count{0};
    return count;
}

vk::ContextOptions context_options(const SceneOptions& options) {
    vk::ContextOptions context;
    const char* env = std::getenv("VKPHONG_VALIDATION");
    context.validation = options.validation || (env && std::string(env) == "1");
    context.device_selector = options.device;
    context.verbose = options.verbose;
    context.validation_messages = &validation_message_count();
    context.memory_budget = uint64_t(options.memory_budget_mib) << 20;
    return context;
}

bool report_validation_messages() {
    uint32_t messages = validation_message_count();
    if (messages == 0)
        return false;
    std::cerr << "error: the validation layer reported " << messages << " message(s)\n";
    return true;
}

int exit_code_after_validation() {
    return report_validation_messages() ? EXIT_VALIDATION : EXIT_OK;
}

} // namespace app
