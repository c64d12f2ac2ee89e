// `vkphong batch JOBS.json`: many renders in one process. One Vulkan instance and device, one
// renderer and pipeline cache for all jobs; a model (CPU and GPU) is kept while consecutive jobs
// use it and freed when the batch moves on, so memory stays bounded by the largest model.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "app/batch_jobs.h"
#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/frame_output.h"
#include "app/frame_sequence.h"
#include "app/headless.h"
#include "app/printable.h"
#include "app/progress.h"
#include "app/scene_options.h"
#include "app/shard.h"
#include "app/startup.h"
#include "base/cpu_time.h"
#include "base/input_error.h"
#include "base/stop_signal.h"
#include "base/stopwatch.h"
#include "vk/check.h"

namespace app {
namespace {

namespace fs = std::filesystem;

struct BatchOptions {
    std::string jobs_file;
    std::string output_dir;
    SceneOptions shared; // --device, --validation, --memory-budget, --verbose
    ShardOptions shard;
    bool fail_fast = false;
    bool resume = false;
    bool json = false;
    bool quiet = false;
};

// Where a job's time went (--json): its parts, then the frames' own (frame_sequence.h).
struct JobTimes {
    double load_ms = 0;  // the scene file, the model and its images (none when the model is reused)
    double setup_ms = 0; // the session: the device (first job), the model's upload and the target
    FrameTimes frames;
    double cpu_ms = 0; // the whole process's CPU time over the job, lavapipe's threads included
};

struct JobOutcome {
    size_t index = 0; // in the job file
    enum class Status { Ok, Failed, Skipped } status = Status::Skipped;
    std::string error;
    double seconds = 0;
    bool model_reused = false;
    uint32_t kept_frames = 0; // --resume: frames whose file was there already and was not drawn again
    JobTimes times;
};

const char* status_name(JobOutcome::Status status) {
    switch (status) {
    case JobOutcome::Status::Ok: return "ok";
    case JobOutcome::Status::Failed: return "failed";
    case JobOutcome::Status::Skipped: return "skipped";
    }
    return "failed";
}

// What identifies a loaded model: the same file and load options give the same CPU model (and,
// with the same shininess override, the same GPU model), so the next job may keep it.
struct ModelKey {
    fs::path path;
    bool recompute_tangents = false;
    bool allow_external_uris = false;
    bool pbr_maps = false;
    bool operator==(const ModelKey&) const = default;
};

// The jobs of one shard, in order, on one device.
class BatchRunner {
public:
    // Renders one job, as `render` would, except the frames `keep` says are there already; throws
    // what render would throw. Returns whether the job kept the model the job before it had loaded;
    // adds where the time went to `times`.
    bool run(const BatchJob& job, const std::vector<bool>& keep, Progress& progress, JobTimes& times) {
        FrameOutput output(job.options.output, job.options.frames, "output");
        // Another sample count needs other pipelines and targets: a new session on the same
        // device, which uploads the model again (the held one gave its pixels to the old session).
        const uint32_t samples = job.options.samples == 0 ? 1 : job.options.samples;
        if (session_ && uint32_t(session_->offscreen().samples()) != samples) {
            context_ = session_->take_context();
            session_.reset();
            held_.reset();
        }
        // The first job's device is made while its model loads, as `render` does.
        if (!session_ && !context_ && !device_) {
            vk::ContextOptions options = context_options(job.options);
            options.verbose = false; // the listing is printed after the load's warnings
            device_.emplace(std::move(options), stages_);
        }
        std::optional<ModelKey> key;
        scene::LoadOptions load_options;
        bool reused = false;
        const ModelSource source = [&](const fs::path& path, const scene::LoadOptions& load,
                                       scene::LoadTimings* timings) {
            key = ModelKey{path.lexically_normal(), load.recompute_tangents, load.allow_external_uris,
                           load.pbr_maps};
            load_options = load;
            const bool same_file = held_ && *key == *held_;
            if (scene_) {
                held_.reset(); // the held model moves into this job or goes, whether or not the job succeeds
                if (same_file) {
                    reused = true;
                    return std::move(scene_->model);
                }
                scene_->model = {}; // the last model's CPU side goes before the next one loads
            }
            return scene::load_model(path, load, timings);
        };
        base::Stopwatch watch;
        auto next = std::make_unique<LoadedScene>(load_scene(job.options, source));
        if (reused && next->config.shininess != last_shininess_) {
            // Another material.shininess override needs another GPU model, and the held CPU model
            // gave its pixels to the GPU: load the file again.
            reused = false;
            next->model = scene::load_model(key->path, load_options, &next->load_timings);
        }
        times.load_ms += watch.lap_ms();
        const fs::path folder = fs::path(output.path(0)).parent_path();
        if (!folder.empty())
            fs::create_directories(folder);
        if (device_) {
            context_ = device_->get();
            device_.reset();
            if (job.options.verbose) // --verbose is the batch's, the same in every job
                std::cerr << context_->device_report;
        }
        if (!session_)
            session_.emplace(*next, std::move(context_));
        else
            session_->set_scene(*next, reused);
        times.setup_ms += watch.lap_ms();
        const std::optional<float> next_shininess = next->config.shininess;
        scene_ = std::move(next);
        held_ = key;
        last_shininess_ = next_shininess;
        // No "wrote" lines: the summary lists the outputs. Each run of frames still to draw in one go.
        for (uint32_t begin = 0; begin < job.options.frames;) {
            if (keep[begin]) {
                ++begin;
                continue;
            }
            uint32_t end = begin + 1;
            while (end < job.options.frames && !keep[end])
                ++end;
            render_frames(*session_, job.options, {begin, end}, output, progress, false, {}, &times.frames);
            begin = end;
        }
        output.finish();
        return reused;
    }

private:
    std::unique_ptr<LoadedScene> scene_; // the last job's scene; the session draws it
    std::optional<ModelKey> held_;       // the model scene_ holds, while it can be reused
    std::optional<float> last_shininess_;
    StageLog stages_; // DeviceStart's; batch reports its own timings
    std::optional<DeviceStart> device_;     // until the first session takes the context
    std::unique_ptr<vk::Context> context_; // between sessions
    std::optional<HeadlessSession> session_;
};

// --resume: which frames of `job` have their file already. Files are written whole under a
// temporary name and renamed into place, so a file that exists is complete. A stream keeps nothing.
std::vector<bool> frames_to_keep(const BatchJob& job, bool resume) {
    std::vector<bool> keep(job.options.frames, false);
    const FrameOutput output(job.options.output, job.options.frames, "output");
    if (!resume || output.is_stream())
        return keep;
    for (uint32_t i = 0; i < job.options.frames; ++i) {
        std::error_code error;
        keep[i] = fs::is_regular_file(output.path(i), error);
    }
    return keep;
}

size_t count(const std::vector<JobOutcome>& outcomes, JobOutcome::Status status) {
    return static_cast<size_t>(std::count_if(outcomes.begin(), outcomes.end(),
                                             [status](const JobOutcome& o) { return o.status == status; }));
}

// The "timings" object: the parts in ms, the frames drawn (kept ones not counted), CPU seconds and
// frames per CPU second.
nlohmann::json times_json(const JobTimes& t) {
    const double cpu_seconds = t.cpu_ms / 1000.0;
    return {{"load_ms", t.load_ms},
            {"setup_ms", t.setup_ms},
            {"draw_ms", t.frames.draw_ms},
            {"gpu_ms", t.frames.gpu_ms},
            {"readback_ms", t.frames.readback_ms},
            {"encode_write_ms", t.frames.encode_write_ms},
            {"write_wait_ms", t.frames.write_wait_ms},
            {"frames_drawn", t.frames.frames},
            {"cpu_seconds", cpu_seconds},
            {"frames_per_cpu_second", cpu_seconds > 0.0 ? t.frames.frames / cpu_seconds : 0.0}};
}

nlohmann::json summary_json(const std::vector<BatchJob>& jobs, const std::vector<JobOutcome>& outcomes,
                            const Shard& shard, double seconds, double cpu_ms) {
    nlohmann::json list = nlohmann::json::array();
    JobTimes total;
    total.cpu_ms = cpu_ms;
    for (const JobOutcome& o : outcomes) {
        total.load_ms += o.times.load_ms;
        total.setup_ms += o.times.setup_ms;
        total.frames.frames += o.times.frames.frames;
        total.frames.draw_ms += o.times.frames.draw_ms;
        total.frames.gpu_ms += o.times.frames.gpu_ms;
        total.frames.readback_ms += o.times.frames.readback_ms;
        total.frames.encode_write_ms += o.times.frames.encode_write_ms;
        total.frames.write_wait_ms += o.times.frames.write_wait_ms;
        const SceneOptions& job = jobs[o.index].options;
        list.push_back({{"index", o.index},
                        {"model", job.model.empty() ? nlohmann::json(nullptr) : nlohmann::json(job.model)},
                        {"output", job.output},
                        {"frames", job.frames},
                        {"status", status_name(o.status)},
                        {"error", o.error.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.error)},
                        {"model_reused", o.model_reused},
                        {"kept_frames", o.kept_frames},
                        {"seconds", o.seconds},
                        {"timings", times_json(o.times)}});
    }
    nlohmann::json timings = times_json(total);
    // What is not the frames' own GPU time: loads, uploads, readback, encoding, waits.
    timings["beyond_gpu_share"] = seconds > 0.0 ? 1.0 - total.frames.gpu_ms / (seconds * 1000.0) : 0.0;
    return {{"jobs", list},
            {"shard", {{"index", shard.index}, {"count", shard.count}}},
            {"total_jobs", jobs.size()},
            {"ok", count(outcomes, JobOutcome::Status::Ok)},
            {"failed", count(outcomes, JobOutcome::Status::Failed)},
            {"skipped", count(outcomes, JobOutcome::Status::Skipped)},
            {"seconds", seconds},
            {"timings", timings},
            {"pass", count(outcomes, JobOutcome::Status::Ok) == outcomes.size()}};
}

void print_text_summary(const std::vector<BatchJob>& jobs, const std::vector<JobOutcome>& outcomes, double seconds) {
    for (const JobOutcome& o : outcomes) {
        char time[32];
        std::snprintf(time, sizeof time, "%.2f s", o.seconds);
        std::cout << "job " << o.index << ": " << status_name(o.status) << " " << time << " "
                  << printable(jobs[o.index].options.output);
        if (!o.error.empty())
            std::cout << " (" << o.error << ")";
        else if (o.kept_frames > 0)
            std::cout << " (kept " << o.kept_frames << " of " << jobs[o.index].options.frames << " frames)";
        std::cout << "\n";
    }
    char total[32];
    std::snprintf(total, sizeof total, "%.2f s", seconds);
    std::cout << outcomes.size() << " jobs: " << count(outcomes, JobOutcome::Status::Ok) << " ok, "
              << count(outcomes, JobOutcome::Status::Failed) << " failed, "
              << count(outcomes, JobOutcome::Status::Skipped) << " skipped, " << total << "\n";
}

int run_batch(const BatchOptions& options) {
    const base::Stopwatch watch;
    const std::vector<BatchJob> jobs = parse_batch_file(options.jobs_file, options.shared, options.output_dir);
    const Shard shard = resolve_shard(options.shard, std::getenv);
    const ItemRange range = shard_range(jobs.size(), shard);

    std::vector<JobOutcome> outcomes;
    std::vector<std::vector<bool>> keep; // per outcome, per frame
    uint64_t frames = 0;
    for (uint64_t i = range.begin; i < range.end; ++i) {
        outcomes.push_back({static_cast<size_t>(i)});
        keep.push_back(frames_to_keep(jobs[i], options.resume));
        outcomes.back().kept_frames = static_cast<uint32_t>(std::count(keep.back().begin(), keep.back().end(), true));
        frames += jobs[i].options.frames - outcomes.back().kept_frames;
    }
    int code = EXIT_OK;
    {
        BatchRunner runner;
        base::DeferStop defer; // SIGINT/SIGTERM: finish the frame being drawn and its file, then stop
        base::StopCutsLongFrames cut; // ... unless the frame is still drawing a second later
        Progress progress(frames, !options.quiet);
        bool stop = false;
        for (size_t n = 0; n < outcomes.size(); ++n) {
            JobOutcome& outcome = outcomes[n];
            if (stop)
                break; // --fail-fast: the rest stay "skipped"
            if (outcome.kept_frames == jobs[outcome.index].options.frames) {
                outcome.status = JobOutcome::Status::Ok; // --resume: every file is there; the model is not loaded
                continue;
            }
            const base::Stopwatch job_watch;
            const double job_cpu_start = base::cpu_ms(CLOCK_PROCESS_CPUTIME_ID);
            try {
                outcome.model_reused = runner.run(jobs[outcome.index], keep[n], progress, outcome.times);
                outcome.status = JobOutcome::Status::Ok;
            } catch (const base::InputError& e) {
                outcome.error = e.what();
            } catch (const fs::filesystem_error& e) {
                outcome.error = e.what();
            }
            outcome.seconds = job_watch.seconds();
            outcome.times.cpu_ms = base::cpu_ms(CLOCK_PROCESS_CPUTIME_ID) - job_cpu_start;
            if (outcome.status != JobOutcome::Status::Ok) {
                outcome.status = JobOutcome::Status::Failed;
                progress.clear();
                std::cerr << "error: job " << outcome.index << ": " << outcome.error << "\n";
                code = EXIT_BAD_INPUT;
                stop = options.fail_fast;
            }
        }
        progress.finish();
    }
    const double seconds = watch.seconds();
    if (options.json)
        std::cout << dump_json(summary_json(jobs, outcomes, shard, seconds, base::cpu_ms(CLOCK_PROCESS_CPUTIME_ID)))
                  << "\n";
    else
        print_text_summary(jobs, outcomes, seconds);
    const int validation = exit_code_after_validation();
    return code != EXIT_OK ? code : validation;
}

} // namespace

void register_batch_command(CLI::App& root, CommandAction& selected) {
    auto options = std::make_shared<BatchOptions>();
    CLI::App* command = root.add_subcommand(
        "batch", "headless: render the jobs of a job file (docs/batch-file.md) in one process, each output as "
                 "`vkphong render` writes it");
    command->add_option("JOBS", options->jobs_file, "job file (JSON, version 1)")->required();
    command->add_option("--output-dir", options->output_dir,
                        "folder the jobs' relative output paths are in (default: the working folder)");
    add_shard_options(*command, options->shard);
    command->add_flag("--fail-fast", options->fail_fast, "stop at the first job that fails");
    command->add_flag("--resume", options->resume,
                      "draw only the frames whose output file is missing (after a stopped or requeued run: "
                      "files are written whole, so one that exists is complete)");
    command->add_flag("--json", options->json, "print the summary as one JSON object");
    command->add_flag("-q,--quiet", options->quiet, "no progress line on the terminal");
    add_device_options(*command, options->shared);
    command->callback([&selected, options] { selected = [options] { return run_batch(*options); }; });
}

} // namespace app
