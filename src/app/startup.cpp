#include "app/startup.h"

#include <algorithm>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "base/cpu_time.h"

namespace app {

using base::cpu_ms;

StageLog::StageLog() : start_(std::chrono::steady_clock::now()) {}

StageLog::Mark StageLog::mark() const {
    double wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
    return {wall, cpu_ms(CLOCK_PROCESS_CPUTIME_ID)};
}

void StageLog::end(const std::string& name, Mark since) {
    Mark now = mark();
    add({name, since.wall_ms, now.wall_ms, now.cpu_ms - since.cpu_ms});
}

void StageLog::add(StageTime stage) {
    stages_.push_back(std::move(stage));
}

const StageTime* StageLog::find(const std::string& name) const {
    auto it = std::find_if(stages_.begin(), stages_.end(), [&](const StageTime& s) { return s.name == name; });
    return it == stages_.end() ? nullptr : &*it;
}

double StageLog::overlap_ms(const std::string& a, const std::string& b) const {
    const StageTime* x = find(a);
    const StageTime* y = find(b);
    if (!x || !y)
        return 0;
    return std::max(0.0, std::min(x->end_ms, y->end_ms) - std::max(x->start_ms, y->start_ms));
}

nlohmann::json StageLog::json() const {
    nlohmann::json out = nlohmann::json::object();
    for (const StageTime& s : stages_)
        out[s.name] = {{"start", s.start_ms}, {"end", s.end_ms}, {"wall", s.wall_ms()}, {"cpu", s.cpu_ms}};
    out["overlap_load_device"] = overlap_ms("load", "device");
    return out;
}

void StageLog::print(std::ostream& out) const {
    std::vector<StageTime> in_order = stages_;
    std::stable_sort(in_order.begin(), in_order.end(),
                     [](const StageTime& a, const StageTime& b) { return a.start_ms < b.start_ms; });
    out << std::fixed << std::setprecision(1);
    for (const StageTime& s : in_order)
        out << "stage " << s.name << ": " << s.start_ms << " to " << s.end_ms << " ms (wall "
            << s.wall_ms() << " ms, CPU " << s.cpu_ms << " ms)\n";
    out << "stages load and device overlapped " << overlap_ms("load", "device") << " ms\n";
    out << std::defaultfloat;
}

void print_upload_split(std::ostream& out, const render::UploadSplit& split) {
    out << std::fixed << std::setprecision(1) << "upload images: fill staging " << split.fill_ms << " ms (CPU "
        << split.fill_cpu_ms << " ms), buffer-to-image copies " << split.copy_ms << " ms (CPU "
        << split.copy_cpu_ms << " ms)\n"
        << std::defaultfloat;
}

DeviceStart::DeviceStart(vk::ContextOptions options, StageLog& log) : log_(log) {
    future_ = std::async(std::launch::async, [this, options = std::move(options)] {
        stage_.name = "device";
        stage_.start_ms = log_.mark().wall_ms;
        double cpu_start = cpu_ms(CLOCK_THREAD_CPUTIME_ID);
        auto context = std::make_unique<vk::Context>(options);
        // Read only after the future is ready, which orders these writes before the reads.
        stage_.cpu_ms = cpu_ms(CLOCK_THREAD_CPUTIME_ID) - cpu_start;
        stage_.end_ms = log_.mark().wall_ms;
        return context;
    });
}

std::unique_ptr<vk::Context> DeviceStart::get() {
    std::unique_ptr<vk::Context> context = future_.get();
    log_.add(stage_);
    return context;
}

StartedScene start_scene(const SceneOptions& options, StageLog& log) {
    vk::ContextOptions context_options = app::context_options(options);
    bool verbose = context_options.verbose;
    context_options.verbose = false; // printed below, after the load's warnings
    StageLog::Mark start = log.mark();
    StartedScene started;
    {
        DeviceStart device(std::move(context_options), log);
        started.scene = load_scene(options);
        StageLog::Mark loaded = log.mark();
        started.context = device.get();
        // The process's CPU time from the start until both are done, less the device thread's.
        double both_cpu = log.mark().cpu_ms - start.cpu_ms;
        log.add({"load", start.wall_ms, loaded.wall_ms, both_cpu - log.find("device")->cpu_ms});
    }
    if (verbose)
        std::cerr << started.context->device_report;
    return started;
}

} // namespace app
