// `vkphong render`: headless frames to PNG files, or a raw RGBA stream with -o -.
#include <cstdlib>
#include <memory>

#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/frame_output.h"
#include "app/frame_sequence.h"
#include "app/headless.h"
#include "app/progress.h"
#include "app/scene_options.h"
#include "app/shard.h"
#include "app/startup.h"
#include "base/heap.h"
#include "base/stop_signal.h"

namespace app {
namespace {

struct RenderOptions {
    SceneOptions scene;
    ShardOptions shard;
    bool quiet = false;
};

int run_render(const RenderOptions& render) {
    const SceneOptions& options = render.scene;
    FrameOutput output(options.output.empty() ? "vkphong.png" : options.output, options.frames,
                       "--output"); // rejects a bad pattern before any work
    const ItemRange range = shard_range(options.frames, resolve_shard(render.shard, std::getenv));
    if (range.begin == range.end)
        return EXIT_OK; // more shards than frames: this one has none
    StageLog stages;
    StartedScene started = start_scene(options, stages); // the device is made while the model loads
    LoadedScene& scene = started.scene;
    render::UploadSplit upload_split;

    {
        StageLog::Mark stage_start = stages.mark();
        HeadlessSession session(scene, std::move(started.context));
        stages.end("session", stage_start);
        upload_split = session.offscreen().timings().upload.images;
        stage_start = stages.mark();
        base::DeferStop defer; // SIGINT/SIGTERM: finish the frame being drawn and its file, then stop
        base::StopCutsLongFrames cut; // ... unless the frame is still drawing a second later
        Progress progress(range.end - range.begin, !render.quiet);
        render_frames(session, options, range, output, progress, !progress.active(), [&] {
            stages.end("first_frame", stage_start); // includes the pipelines' first use
            stage_start = stages.mark();
        });
        if (range.end - range.begin > 1)
            stages.end("other_frames", stage_start);
        progress.finish();
        output.finish();
    }
    if (options.verbose) {
        stages.print(std::cerr);
        print_upload_split(std::cerr, upload_split);
        std::cerr << "heap pages: " << base::heap_pages_setting() << '\n';
    }
    return exit_code_after_validation();
}

} // namespace

void register_render_command(CLI::App& root, CommandAction& selected) {
    auto options = std::make_shared<RenderOptions>();
    CLI::App* command =
        root.add_subcommand("render", "headless: render frame(s) to PNG, no window system needed");
    add_scene_options(*command, options->scene, true);
    add_shard_options(*command, options->shard);
    command->add_flag("-q,--quiet", options->quiet, "no progress line on the terminal");
    command->callback([&selected, options] { selected = [options] { return run_render(*options); }; });
}

} // namespace app
