#include "app/batch_jobs.h"

#include <bit>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/frame_output.h"
#include "base/input_error.h"

namespace app {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr int BATCH_FILE_VERSION = 1;

// Parsing context: the file's name, its folder (for model and scene paths) and the output folder.
struct Where {
    std::string file;
    fs::path folder;
    fs::path output_dir;
    [[noreturn]] void fail(const std::string& path, const std::string& problem) const {
        throw base::InputError(file + ": " + path + ": " + problem);
    }
};

std::string string_field(const json& value, const Where& where, const std::string& path) {
    if (!value.is_string())
        where.fail(path, "must be a string");
    return value.get<std::string>();
}

double number_field(const json& value, const Where& where, const std::string& path, double min, double max) {
    if (!value.is_number() || !std::isfinite(value.get<double>()))
        where.fail(path, "must be a number");
    const double number = value.get<double>();
    if (number < min || number > max)
        where.fail(path, "must be in " + std::to_string(min) + " .. " + std::to_string(max));
    return number;
}

uint32_t count_field(const json& value, const Where& where, const std::string& path, uint32_t min, uint32_t max) {
    if (!value.is_number_integer() || value.get<int64_t>() < min || value.get<int64_t>() > max)
        where.fail(path, "must be a whole number from " + std::to_string(min) + " to " + std::to_string(max));
    return value.get<uint32_t>();
}

bool bool_field(const json& value, const Where& where, const std::string& path) {
    if (!value.is_boolean())
        where.fail(path, "must be true or false");
    return value.get<bool>();
}

// A check of the render option it maps to, its message's "--option: " replaced by the JSON path.
template <typename Check> void check_as_field(const Where& where, const std::string& path, Check check) {
    try {
        check();
    } catch (const base::InputError& e) {
        const std::string message = e.what();
        const size_t colon = message.find(": ");
        where.fail(path, colon == std::string::npos ? message : message.substr(colon + 2));
    }
}

using FieldReader = std::function<void(const json&, const Where&, const std::string&, BatchJob&)>;

// The job fields and the render option each one sets.
const std::map<std::string, FieldReader>& job_fields() {
    static const std::map<std::string, FieldReader> fields = {
        {"model", [](const json& v, const Where& w, const std::string& p,
                     BatchJob& job) { job.options.model = (w.folder / string_field(v, w, p)).string(); }},
        {"scene", [](const json& v, const Where& w, const std::string& p,
                     BatchJob& job) { job.options.scene_file = (w.folder / string_field(v, w, p)).string(); }},
        {"output",
         [](const json& v, const Where& w, const std::string& p, BatchJob& job) {
             const std::string output = string_field(v, w, p);
             if (output.empty() || output == "-")
                 w.fail(p, "must name a file (a raw stream is for `vkphong render -o -`)");
             job.options.output = (w.output_dir / output).string();
         }},
        {"size",
         [](const json& v, const Where& w, const std::string& p, BatchJob& job) {
             job.options.size = string_field(v, w, p);
             check_as_field(w, p, [&] { parse_size(job.options.size); });
         }},
        {"time", [](const json& v, const Where& w, const std::string& p,
                    BatchJob& job) { job.options.time = number_field(v, w, p, -1.0e6, 1.0e6); }},
        {"frames", [](const json& v, const Where& w, const std::string& p,
                      BatchJob& job) { job.options.frames = count_field(v, w, p, 1, 1000000); }},
        {"fps", [](const json& v, const Where& w, const std::string& p,
                   BatchJob& job) { job.options.fps = number_field(v, w, p, 0.001, 10000.0); }},
        {"debug",
         [](const json& v, const Where& w, const std::string& p, BatchJob& job) {
             job.options.debug = string_field(v, w, p);
             check_as_field(w, p, [&] { parse_debug_view(job.options.debug); });
         }},
        {"shading",
         [](const json& v, const Where& w, const std::string& p, BatchJob& job) {
             job.options.shading = string_field(v, w, p);
             if (job.options.shading != "phong" && job.options.shading != "blinn")
                 w.fail(p, "must be \"phong\" or \"blinn\"");
         }},
        {"lights", [](const json& v, const Where& w, const std::string& p,
                      BatchJob& job) { job.options.lights = string_field(v, w, p); }},
        {"camera", [](const json& v, const Where& w, const std::string& p,
                      BatchJob& job) { job.options.camera = count_field(v, w, p, 0, 1000000); }},
        {"recompute_tangents", [](const json& v, const Where& w, const std::string& p,
                                  BatchJob& job) { job.options.recompute_tangents = bool_field(v, w, p); }},
        {"allow_external_uris", [](const json& v, const Where& w, const std::string& p,
                                   BatchJob& job) { job.options.allow_external_uris = bool_field(v, w, p); }},
        {"samples",
         [](const json& v, const Where& w, const std::string& p, BatchJob& job) {
             job.options.samples = count_field(v, w, p, 1, 8);
             if (std::popcount(job.options.samples) != 1)
                 w.fail(p, "must be 1, 2, 4 or 8");
         }},
        {"shadows",
         [](const json& v, const Where& w, const std::string& p, BatchJob& job) {
             job.options.shadows = string_field(v, w, p);
             if (job.options.shadows != "on" && job.options.shadows != "off")
                 w.fail(p, "must be \"on\" or \"off\"");
         }},
        {"animation", [](const json& v, const Where& w, const std::string& p,
                         BatchJob& job) { job.options.animation = string_field(v, w, p); }},
    };
    return fields;
}

void read_fields(const json& object, const Where& where, const std::string& path, BatchJob& job) {
    if (!object.is_object())
        where.fail(path, "must be an object");
    for (const auto& [key, value] : object.items()) {
        const auto field = job_fields().find(key);
        if (field == job_fields().end())
            where.fail(path + "." + key, "unknown key");
        field->second(value, where, path + "." + key, job);
    }
}

} // namespace

std::vector<BatchJob> parse_batch_file(const fs::path& path, const SceneOptions& base, const fs::path& output_dir) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw base::InputError(path.string() + ": cannot read file");
    std::stringstream text;
    text << in.rdbuf();
    const Where where{path.string(), path.parent_path(), output_dir};
    json root;
    try {
        root = json::parse(text.str());
    } catch (const json::parse_error& e) {
        throw base::InputError(path.string() + ": not valid JSON (" + e.what() + ")");
    }
    if (!root.is_object())
        where.fail("(root)", "must be an object");
    for (const auto& [key, value] : root.items()) {
        if (key != "version" && key != "defaults" && key != "jobs")
            where.fail(key, "unknown key");
    }
    if (!root.contains("version") || root["version"] != BATCH_FILE_VERSION)
        where.fail("version", "must be 1");
    if (!root.contains("jobs") || !root["jobs"].is_array() || root["jobs"].empty())
        where.fail("jobs", "must be a non-empty array of jobs");

    BatchJob defaults;
    defaults.options = base;
    if (root.contains("defaults"))
        read_fields(root["defaults"], where, "defaults", defaults);
    std::vector<BatchJob> jobs;
    std::map<std::string, size_t> outputs; // output -> first job writing it
    for (size_t i = 0; i < root["jobs"].size(); ++i) {
        const std::string job_path = "jobs[" + std::to_string(i) + "]";
        BatchJob job = defaults;
        read_fields(root["jobs"][i], where, job_path, job);
        if (job.options.output.empty())
            where.fail(job_path + ".output", "missing (each job needs its own output)");
        check_as_field(where, job_path + ".output", [&] { FrameOutput(job.options.output, job.options.frames, ""); });
        const auto [first, added] = outputs.emplace(fs::path(job.options.output).lexically_normal().string(), i);
        if (!added)
            where.fail(job_path + ".output", "the same as jobs[" + std::to_string(first->second) + "]'s");
        jobs.push_back(std::move(job));
    }
    return jobs;
}

} // namespace app
