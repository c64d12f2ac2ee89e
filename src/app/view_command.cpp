// `vkphong view`: the windowed viewer's command line (the viewer itself is app/viewer.cpp).
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>

#include "app/commands.h"
#include "app/viewer.h"
#include "app/viewer_hooks.h"
#include "app/viewer_input.h"

namespace app {

namespace {

// A repeatable hook option written as `format` (FRAME:WxH, FRAME:PATH): checked with `parse` on
// the command line, stored as what it parses to.
template <class Hook>
CLI::Option* add_frame_hooks(CLI::App* command, const std::string& name, const std::string& format,
                             const std::string& example, const std::string& description, std::vector<Hook>& hooks,
                             std::optional<Hook> (*parse)(std::string_view)) {
    const std::string expected = "expected " + format + ", e.g. " + example;
    return command
        ->add_option_function<std::vector<std::string>>(
            name,
            [&hooks, parse](const std::vector<std::string>& texts) {
                for (const std::string& text : texts)
                    hooks.push_back(*parse(text));
            },
            format + ": " + description)
        ->check(CLI::Validator([parse, expected](std::string& text) { return parse(text) ? std::string() : expected; },
                               format));
}

} // namespace

void register_view_command(CLI::App& root, CommandAction& selected) {
    auto options = std::make_shared<ViewOptions>();
    CLI::App* command =
        root.add_subcommand("view", "windowed viewer (GLFW); 'vkphong view --help' lists the controls");
    command->footer(VIEWER_CONTROLS_HELP);
    add_scene_options(*command, options->scene, false);
    options->scene.any_shading = true; // B and the panel switch to PBR at any time
    command->add_option("--present-mode", options->present_mode, "fifo (default) | mailbox | immediate")
        ->check(CLI::IsMember({"fifo", "mailbox", "immediate"}));
    command
        ->add_option("--shader-dir", options->shader_dir,
                     "GLSL sources that Ctrl+R recompiles (shaders_glsl/)")
        ->check(CLI::ExistingDirectory);
    command->add_option("--panel", options->panel, "show the panel at start: on (default) or off (G toggles it)")
        ->transform(CLI::CheckedTransformer(std::map<std::string, bool>{{"on", true}, {"off", false}}));

    // What scripts, tests and soaks drive the viewer with, apart from what a person uses.
    const std::string automation = "Automation hooks (tests, soaks, screenshots)";
    command->add_option("--frames", options->frames, "quit after N presented frames (each one drawn, at rest too)")
        ->check(CLI::Range(1u, 100000000u))
        ->group(automation);
    command
        ->add_option("--screenshot", options->screenshot, "save the last presented frame (with --frames) as PNG")
        ->group(automation);
    add_frame_hooks(command, "--resize-at", "FRAME:WxH", "3:800x600", "resize the window after that frame",
                    options->resize_at, parse_resize_hook)
        ->group(automation);
    add_frame_hooks(command, "--drop-at", "FRAME:PATH", "2:model.gltf",
                    "open PATH after that frame as if it were dropped on the window", options->drop_at,
                    parse_path_hook)
        ->group(automation);
    command
        ->add_option("--panel-edits-at", options->panel_edits_at,
                     "after that frame, change lights and material through the panel's state")
        ->group(automation);
    add_frame_hooks(command, "--save-scene-at", "FRAME:PATH", "3:scene.json",
                    "the panel's Save scene to PATH after that frame", options->save_scene_at, parse_path_hook)
        ->group(automation);
    command->add_option("--reload-shaders-at", options->reload_shaders_at, "Ctrl+R after that frame")
        ->group(automation);
    command
        ->add_option("--iconify-at", options->iconify_at, "minimise after that frame, restore 0.5 s later")
        ->group(automation);
    command
        ->add_option("--cycle-every", options->cycle_every,
                     "every N frames the next of resize, minimise, R, Ctrl+R and P (soaks)")
        ->check(CLI::Range(1u, 100000000u))
        ->group(automation);
    command
        ->add_option("--key-at", options->key_at,
                     "SECONDS:KEY: type KEY that long after the first frame (a-z, 0-9, [, ], space, tab, esc, "
                     "ctrl+KEY)")
        ->check(CLI::Validator(
            [](std::string& text) {
                size_t colon = text.find(':');
                char* end = nullptr;
                double seconds = colon == std::string::npos ? -1.0 : std::strtod(text.c_str(), &end);
                return end == text.c_str() + colon && std::isfinite(seconds) && seconds >= 0.0 &&
                               parse_key_name(text.substr(colon + 1))
                           ? std::string()
                           : std::string("expected SECONDS:KEY, e.g. 2.5:space");
            },
            "SECONDS:KEY"))
        ->group(automation);
    command
        ->add_option("--quit-after", options->quit_after,
                     "close the window (as Esc) that many seconds after the first frame")
        ->check(CLI::Range(0.0, 1.0e6))
        ->group(automation);
    command->callback([&selected, options, command] {
        options->paused = command->count("--time") > 0; // --time freezes time; Space releases it
        selected = [options] { return run_viewer(*options, load_scene(options->scene)); };
    });
}

} // namespace app
