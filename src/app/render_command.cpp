// `vkphong render`: headless frames to PNG files.
#include <cstdio>
#include <iostream>
#include <memory>
#include <regex>

#include <sys/stat.h>
#include <unistd.h>

#include "app/commands.h"
#include "app/headless.h"
#include "app/memory_report.h"
#include "app/scene_options.h"
#include "app/startup.h"
#include "base/input_error.h"
#include "base/stop_signal.h"

namespace app {
namespace {

// With --frames N > 1 the output must hold exactly one printf integer conversion (%d, %04d).
std::string frame_path(const std::string& pattern, uint32_t frames, uint32_t index) {
    if (frames == 1)
        return pattern;
    static const std::regex one_conversion("([^%]|%%)*%0?[0-9]{0,2}d([^%]|%%)*");
    if (!std::regex_match(pattern, one_conversion))
        throw base::InputError("--output: with --frames " + std::to_string(frames) +
                               " the path needs one %d-style frame number, e.g. out_%04d.png");
    std::vector<char> buffer(pattern.size() + 32);
    std::snprintf(buffer.data(), buffer.size(), pattern.c_str(), index);
    return buffer.data();
}

// Whether `path` is the file our stdout is (-o /dev/stdout): then "wrote PATH" goes to stderr, so
// the PNG stream stays clean.
bool is_standard_output(const std::string& path) {
    struct stat file {};
    struct stat out {};
    return ::stat(path.c_str(), &file) == 0 && ::fstat(STDOUT_FILENO, &out) == 0 &&
           file.st_dev == out.st_dev && file.st_ino == out.st_ino;
}

int run_render(const SceneOptions& options) {
    std::string output = options.output.empty() ? "vkphong.png" : options.output;
    frame_path(output, options.frames, 0); // reject a bad pattern before any work
    StageLog stages;
    StartedScene started = start_scene(options, stages); // the device is made while the model loads
    LoadedScene& scene = started.scene;

    {
        StageLog::Mark stage_start = stages.mark();
        HeadlessSession session(scene, std::move(started.context));
        stages.end("session", stage_start);
        stage_start = stages.mark();
        base::DeferStop defer; // SIGINT/SIGTERM: finish the frame being drawn and its file, then stop
        bool progress = options.frames > 1 && isatty(STDERR_FILENO);
        image::Rgba8Image frame;
        for (uint32_t i = 0; i < options.frames; ++i) {
            session.draw(options.time + i / options.fps, true);
            session.read_pixels(frame);
            std::string path = frame_path(output, options.frames, i);
            image::write_png(path, frame);
            if (progress)
                std::cerr << "\rframe " << (i + 1) << "/" << options.frames << std::flush;
            else
                (is_standard_output(path) ? std::cerr : std::cout) << "wrote " << path << "\n";
            report_memory(i + 1);
            if (i == 0 || i + 1 == options.frames) {
                stages.end(i == 0 ? "first_frame" : "other_frames", stage_start);
                stage_start = stages.mark();
            }
            if (progress && base::pending_stop_signal() != 0)
                std::cerr << "\n"; // the error line goes below the counter
            base::throw_if_stopped(" after " + std::to_string(i + 1) + " of " +
                                   std::to_string(options.frames) + " frames");
        }
        if (progress)
            std::cerr << "\n";
    }
    if (options.verbose)
        stages.print(std::cerr);
    return exit_code_after_validation();
}

} // namespace

void register_render_command(CLI::App& root, CommandAction& selected) {
    auto options = std::make_shared<SceneOptions>();
    CLI::App* command =
        root.add_subcommand("render", "headless: render frame(s) to PNG, no window system needed");
    add_scene_options(*command, *options, true);
    command->callback([&selected, options] { selected = [options] { return run_render(*options); }; });
}

} // namespace app
