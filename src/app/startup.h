// Start-up of the headless commands: the Vulkan device is made on a thread of its own
// while this thread parses the model and decodes its images, which need no device, and every
// stage is logged with its wall-clock span and CPU time, so that `bench` and `-v` show the
// overlap. DeviceStart alone serves a command that makes one device and then loads models.
#pragma once
#include <chrono>
#include <future>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "app/scene_options.h"
#include "render/image_upload.h"
#include "vk/context.h"

namespace app {

struct StageTime {
    std::string name;
    double start_ms = 0; // wall clock, from the StageLog's creation
    double end_ms = 0;
    double cpu_ms = 0; // CPU time the stage used, all its threads together
    double wall_ms() const { return end_ms - start_ms; }
};

class StageLog {
public:
    // A point to measure a stage from: wall clock and the process's CPU time.
    struct Mark {
        double wall_ms = 0;
        double cpu_ms = 0;
    };

    StageLog();
    Mark mark() const;
    // Ends a stage that ran alone from `since`: the process's CPU time over it is the stage's.
    void end(const std::string& name, Mark since);
    void add(StageTime stage);

    const std::vector<StageTime>& stages() const { return stages_; }
    const StageTime* find(const std::string& name) const;
    // How long stages `a` and `b` ran at the same time (0 when either is missing).
    double overlap_ms(const std::string& a, const std::string& b) const;

    // {"NAME": {"start", "end", "wall", "cpu"}, ..., "overlap_load_device": ms}
    nlohmann::json json() const;
    // One line per stage in order of start, then the overlap of load and device (-v).
    void print(std::ostream& out) const;

private:
    std::chrono::steady_clock::time_point start_;
    std::vector<StageTime> stages_;
};

// "upload images: fill staging W ms (CPU C ms), buffer-to-image copies W ms (CPU C ms)", the
// images' part of stage "session" (-v).
void print_upload_split(std::ostream& out, const render::UploadSplit& split);

// A Vulkan context being made on a thread of its own (stage "device"). Destroying a DeviceStart
// whose get() was never called (the load failed first) waits for the context, destroys it and
// discards its failure, if any: the load's error is the one reported.
class DeviceStart {
public:
    DeviceStart(vk::ContextOptions options, StageLog& log);
    DeviceStart(const DeviceStart&) = delete;
    DeviceStart& operator=(const DeviceStart&) = delete;
    // Waits for the context and logs its stage; rethrows its failure (vk::VulkanError).
    std::unique_ptr<vk::Context> get();

private:
    StageLog& log_;
    StageTime stage_;
    std::future<std::unique_ptr<vk::Context>> future_;
};

struct StartedScene {
    LoadedScene scene;
    std::unique_ptr<vk::Context> context;
};

// load_scene(options) on this thread (stage "load") while DeviceStart makes the context; with
// --verbose the device listing is printed after the load's warnings, as when the two ran in turn.
// Throws the load's base::InputError before any Vulkan failure.
StartedScene start_scene(const SceneOptions& options, StageLog& log);

} // namespace app
