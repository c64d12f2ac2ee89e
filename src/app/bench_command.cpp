// `vkphong bench`: headless (or, with --window, windowed) timing; one JSON object on stdout.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>
#include <sys/resource.h>
#include <unistd.h>

#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/headless.h"
#include "app/printable.h"
#include "app/scene_options.h"
#include "app/startup.h"
#include "app/viewer.h"
#include "base/heap.h"
#include "base/stopwatch.h"

namespace app {
namespace {

struct BenchOptions {
    SceneOptions scene;
    uint32_t frames = 100;
    uint32_t warmup = 10;
    bool window = false;
    bool panel = false; // --window: with the viewer's panel shown
    bool load_only = false;
};

// Median, 95th percentile and minimum of a sample (sorted in place).
nlohmann::json summarise(std::vector<double>& samples) {
    if (samples.empty())
        return nullptr;
    std::sort(samples.begin(), samples.end());
    auto at = [&](double q) {
        return samples[std::min(samples.size() - 1, size_t(q * double(samples.size())))];
    };
    return {{"median", at(0.5)}, {"p95", at(0.95)}, {"min", samples.front()}, {"count", samples.size()}};
}

double peak_rss_mib() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return double(usage.ru_maxrss) / 1024.0; // kilobytes on Linux
}

nlohmann::json load_json(const LoadedScene& scene, double load_ms) {
    const scene::LoadTimings& t = scene.load_timings;
    uint64_t triangles = 0;
    for (const scene::Draw& draw : scene.model.draws)
        triangles += scene.model.primitives[draw.primitive].index_count / 3;
    return {{"model", scene.model.path},
            {"triangles", triangles},
            {"draws", scene.model.draws.size()},
            {"images", scene.model.images.size()},
            {"load_ms",
             {{"total", load_ms},
              {"parse", t.parse_ms},
              {"mesh_decode", t.mesh_decode_ms},
              {"validate", t.validate_ms},
              {"tangents", t.tangents_ms},
              {"image_decode", t.decode_ms}}}};
}

// Pipeline creation for this model with an empty in-memory cache, then again with that cache filled.
nlohmann::json pipeline_json(const render::OffscreenSession& session, const LoadedScene& scene) {
    vk::PipelineCache cache(session.context(), false);
    double cold = 0, warm = 0;
    for (double* ms : {&cold, &warm}) {
        base::Stopwatch watch;
        render::Renderer renderer(session.context(), cache, render::OffscreenTarget::COLOR_FORMAT, session.samples());
        renderer.set_model(scene.model, session.gpu_model(), scene.expected_features());
        *ms = watch.ms();
    }
    return {{"cold", cold},
            {"with_cache", warm},
            {"at_startup", session.timings().pipelines_ms},
            {"disk_cache_was_loaded", session.pipeline_cache().loaded_from_disk()}};
}

nlohmann::json bench_headless(const BenchOptions& options, StartedScene& started, StageLog& stages,
                              nlohmann::json& result) {
    LoadedScene& scene = started.scene;
    StageLog::Mark session_start = stages.mark();
    HeadlessSession session(scene, std::move(started.context));
    stages.end("session", session_start);
    const render::OffscreenSession& offscreen = session.offscreen();
    result["device"] = offscreen.context().properties.deviceName;
    result["driver"] = offscreen.context().driver_info;
    result["samples"] = offscreen.samples();
    result["upload_ms"] = offscreen.timings().upload.upload_ms;
    result["environment_ms"] = session.environment_ms(); // the image-based light's maps (0: none)
    const render::UploadSplit& split = offscreen.timings().upload.images;
    result["upload_images_ms"] = {{"fill", {{"wall", split.fill_ms}, {"cpu", split.fill_cpu_ms}}},
                                  {"copy", {{"wall", split.copy_ms}, {"cpu", split.copy_cpu_ms}}}};
    result["device_setup_ms"] = stages.find("device")->wall_ms();

    StageLog::Mark frame_start = stages.mark();
    render::DrawStats stats = session.draw(options.scene.time, false);
    stages.end("first_frame", frame_start);
    result["first_frame_ms"] = stages.stages().back().wall_ms();
    result["draw_calls"] = stats.draw_calls;

    std::vector<double> wall, gpu, animation, morph;
    for (uint32_t i = 0; i < options.warmup + options.frames; ++i) {
        base::Stopwatch frame;
        session.draw(options.scene.time + i / options.scene.fps, false);
        if (i < options.warmup)
            continue;
        wall.push_back(frame.ms());
        animation.push_back(offscreen.timings().animation_ms);
        morph.push_back(offscreen.timings().morph_ms);
        if (auto gpu_ms = offscreen.last_gpu_ms())
            gpu.push_back(*gpu_ms);
    }
    if (auto statistics = offscreen.last_statistics()) {
        VkExtent2D size = scene.size;
        result["pipeline_statistics"] = {
            {"rasterised_triangles", statistics->clipped_primitives},
            {"fragment_invocations", statistics->fragment_invocations},
            {"fragment_invocations_per_target_pixel",
             double(statistics->fragment_invocations) / (double(size.width) * size.height)}};
    }
    // 1 for a still scene: the maps are drawn once and then only looked up.
    result["shadow_map_renders"] = offscreen.renderer().shadow_map_renders();
    double median_frame = summarise(wall)["median"].get<double>();
    result["frame_ms"] = {{"wall", summarise(wall)}, {"gpu", summarise(gpu)}};
    // CPU time of each frame's pose (animation sampling and node matrices), inside the wall time.
    result["animation_ms"] = summarise(animation);
    // CPU time of each frame's morph target blend (0 where the weights did not change), inside the wall time.
    result["morph_ms"] = summarise(morph);

    base::Stopwatch stage;
    session.draw(options.scene.time, true);
    image::Rgba8Image image;
    session.read_pixels(image);
    result["readback_ms"] = std::max(0.0, stage.lap_ms() - median_frame);
    auto png =
        std::filesystem::temp_directory_path() / ("vkphong-bench-" + std::to_string(getpid()) + ".png");
    image::write_png(png, image);
    result["png_encode_ms"] = stage.lap_ms();
    std::filesystem::remove(png);
    // What `render` of the scene peaks at; the pipeline timings below make two more renderers.
    result["peak_rss_mib"] = peak_rss_mib();
    result["pipelines_ms"] = pipeline_json(offscreen, scene);
    result["peak_rss_with_pipeline_timing_mib"] = peak_rss_mib();
    return result;
}

int run_bench(const BenchOptions& options) {
    StageLog stages;
    StartedScene started;
    bool headless = !options.window && !options.load_only;
    if (headless) {
        started = start_scene(options.scene, stages); // the device is made while the model loads
    } else {
        StageLog::Mark start = stages.mark();
        started.scene = load_scene(options.scene);
        stages.end("load", start);
    }
    const LoadedScene& scene = started.scene;
    nlohmann::json result = load_json(scene, stages.find("load")->wall_ms());
    result["size"] = std::to_string(scene.size.width) + "x" + std::to_string(scene.size.height);
    result["mode"] = options.load_only ? "load-only" : options.window ? "window" : "headless";

    if (options.window) {
        ViewOptions view;
        view.scene = options.scene;
        view.present_mode = "immediate";                   // measure the renderer, not the display's refresh
        view.frames = options.warmup + options.frames + 1; // N frame periods lie between N + 1 presents
        view.paused = true;
        view.panel = options.panel;
        ViewerStats stats;
        int code = run_viewer(view, std::move(started.scene), &stats); // the one load, as `view` makes it
        if (code != EXIT_OK)
            return code;
        // Period i ends with frame i + 1's present: both lists drop the warm-up frames.
        std::vector<double>& frames = stats.frame_ms;
        frames.erase(frames.begin(), frames.begin() + std::min<size_t>(options.warmup, frames.size()));
        // The per-frame lists hold every frame drawn, the first (start-up) one included.
        for (std::vector<double>* per_frame : {&stats.gpu_ms, &stats.panel_gpu_ms, &stats.panel_cpu_ms})
            per_frame->erase(per_frame->begin(),
                             per_frame->begin() + std::min<size_t>(options.warmup + 1, per_frame->size()));
        result["device"] = stats.device;
        result["driver"] = stats.driver;
        result["samples"] = stats.samples;
        result["panel"] = options.panel;
        result["frame_ms"] = {{"wall", summarise(frames)}, {"gpu", summarise(stats.gpu_ms)}};
        if (options.panel) {
            result["panel_gpu_ms"] = summarise(stats.panel_gpu_ms);
            result["panel_cpu_ms"] = summarise(stats.panel_cpu_ms);
        }
    } else if (headless) {
        bench_headless(options, started, stages, result);
    }
    result["stages"] = stages.json();
    result["heap_pages"] = base::heap_pages_setting();
    if (!headless)
        result["peak_rss_mib"] = peak_rss_mib();
    std::cout << dump_json(result) << "\n";
    return exit_code_after_validation();
}

} // namespace

void register_bench_command(CLI::App& root, CommandAction& selected) {
    auto options = std::make_shared<BenchOptions>();
    CLI::App* command = root.add_subcommand("bench", "headless timing; prints a JSON object on stdout");
    add_scene_options(*command, options->scene, false);
    command->add_option("--bench-frames", options->frames, "frames measured (default 100)")
        ->check(CLI::Range(1u, 100000u));
    command->add_option("--warmup", options->warmup, "frames drawn before measuring (default 10)")
        ->check(CLI::Range(0u, 100000u));
    command->add_flag("--window", options->window,
                      "measure through the viewer's swapchain, present to present (needs a display)");
    command->add_flag("--panel", options->panel, "with --window: show the viewer's panel (its cost per frame)");
    command->add_flag("--load-only", options->load_only, "only load the model and time the load stages");
    command->callback([&selected, options] { selected = [options] { return run_bench(*options); }; });
}

} // namespace app
