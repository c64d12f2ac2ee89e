#include "app/batch_jobs.h"

#include <bit>
#include <cmath>
#include <functional>
#include <map>
#include <unordered_map>

#include <nlohmann/json.hpp>

#include "app/frame_output.h"
#include "app/option_values.h"
#include "app/printable.h"
#include "base/input_error.h"
#include "base/input_file.h"
#include "scene/json_place.h"

namespace app {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr int BATCH_FILE_VERSION = 1;
// A job file lists renders: a few kilobytes even for thousands of jobs.
constexpr uint64_t MAX_FILE_BYTES = 16u << 20;
// A valid job file nests 3 levels (jobs[i].field); what reads it must not recurse through more.
constexpr int MAX_NESTING = 64;

// Where job paths are relative to: the job file's folder (models, scenes) and the output folder.
struct Folders {
    fs::path jobs;
    fs::path output;
};

// Every frame of every job is checked against the others' files (outputs_overlap below); this
// bounds the check (at the limit about 70 MiB and 2 s) and a batch's length alike.
constexpr uint64_t MAX_BATCH_FRAMES = 1'000'000;

// A path from the job file. The system would end the name at a NUL byte, so two names that differ
// only after one would be the same file.
std::string path_field(const json& value, const scene::JsonPlace& at) {
    std::string path = at.string(value);
    at.require(path.find('\0') == std::string::npos, "must not contain a NUL byte");
    return path;
}

double number_field(const json& value, const scene::JsonPlace& at, double min, double max) {
    const double number = at.number(value);
    at.require(number >= min && number <= max,
               "must be in " + std::to_string(min) + " .. " + std::to_string(max));
    return number;
}

uint32_t count_field(const json& value, const scene::JsonPlace& at, uint32_t min, uint32_t max) {
    at.require(value.is_number_integer() && value.get<int64_t>() >= min && value.get<int64_t>() <= max,
               "must be a whole number from " + std::to_string(min) + " to " + std::to_string(max));
    return value.get<uint32_t>();
}

// A check of the render option it maps to, its message's "--option: " replaced by the JSON path.
template <typename Check> void check_as_field(const scene::JsonPlace& at, Check check) {
    try {
        check();
    } catch (const base::InputError& e) {
        const std::string message = e.what();
        const size_t colon = message.find(": ");
        at.fail(colon == std::string::npos ? message : message.substr(colon + 2));
    }
}

using FieldReader = std::function<void(const json&, const scene::JsonPlace&, const Folders&, BatchJob&)>;

// The job fields and the render option each one sets.
const std::map<std::string, FieldReader>& job_fields() {
    static const std::map<std::string, FieldReader> fields = {
        {"model", [](const json& v, const scene::JsonPlace& p, const Folders& f,
                     BatchJob& job) { job.options.model = (f.jobs / path_field(v, p)).string(); }},
        {"scene", [](const json& v, const scene::JsonPlace& p, const Folders& f,
                     BatchJob& job) { job.options.scene_file = (f.jobs / path_field(v, p)).string(); }},
        {"environment", [](const json& v, const scene::JsonPlace& p, const Folders& f,
                           BatchJob& job) { job.options.environment = (f.jobs / path_field(v, p)).string(); }},
        {"output",
         [](const json& v, const scene::JsonPlace& p, const Folders& f, BatchJob& job) {
             const std::string output = path_field(v, p);
             if (output.empty() || output == "-")
                 p.fail("must name a file (a raw stream is for `vkphong render -o -`)");
             job.options.output = (f.output / output).string();
         }},
        {"size",
         [](const json& v, const scene::JsonPlace& p, const Folders&, BatchJob& job) {
             job.options.size = p.string(v);
             check_as_field(p, [&] { parse_size(job.options.size); });
         }},
        {"time", [](const json& v, const scene::JsonPlace& p, const Folders&,
                    BatchJob& job) { job.options.time = number_field(v, p, -1.0e6, 1.0e6); }},
        {"frames", [](const json& v, const scene::JsonPlace& p, const Folders&,
                      BatchJob& job) { job.options.frames = count_field(v, p, 1, 1000000); }},
        {"fps", [](const json& v, const scene::JsonPlace& p, const Folders&,
                   BatchJob& job) { job.options.fps = number_field(v, p, 0.001, 10000.0); }},
        {"debug",
         [](const json& v, const scene::JsonPlace& p, const Folders&, BatchJob& job) {
             job.options.debug = p.string(v);
             check_as_field(p, [&] { parse_debug_view(job.options.debug); });
         }},
        {"shading",
         [](const json& v, const scene::JsonPlace& p, const Folders&, BatchJob& job) {
             job.options.shading = p.string(v);
             if (!scene::parse_shading_name(job.options.shading))
                 p.fail("must be \"phong\", \"blinn\" or \"pbr\"");
         }},
        {"lights", [](const json& v, const scene::JsonPlace& p, const Folders&,
                      BatchJob& job) { job.options.lights = p.string(v); }},
        {"camera", [](const json& v, const scene::JsonPlace& p, const Folders&,
                      BatchJob& job) { job.options.camera = count_field(v, p, 0, 1000000); }},
        {"recompute_tangents", [](const json& v, const scene::JsonPlace& p, const Folders&,
                                  BatchJob& job) { job.options.recompute_tangents = p.boolean(v); }},
        {"allow_external_uris", [](const json& v, const scene::JsonPlace& p, const Folders&,
                                   BatchJob& job) { job.options.allow_external_uris = p.boolean(v); }},
        {"samples",
         [](const json& v, const scene::JsonPlace& p, const Folders&, BatchJob& job) {
             job.options.samples = count_field(v, p, 1, 8);
             if (std::popcount(job.options.samples) != 1)
                 p.fail("must be 1, 2, 4 or 8");
         }},
        {"shadows",
         [](const json& v, const scene::JsonPlace& p, const Folders&, BatchJob& job) {
             job.options.shadows = p.string(v);
             check_as_field(p, [&] { check_shadow_choice(job.options.shadows); });
         }},
        {"animation", [](const json& v, const scene::JsonPlace& p, const Folders&,
                         BatchJob& job) { job.options.animation = p.string(v); }},
    };
    return fields;
}

void read_fields(const json& object, const scene::JsonPlace& at, const Folders& folders, BatchJob& job) {
    for (const auto& [key, value] : at.object(object).items()) {
        const auto field = job_fields().find(key);
        if (field == job_fields().end())
            at.key(key).fail("unknown key");
        field->second(value, at.key(key), folders, job);
    }
}

// The file a frame goes to as the system finds it: its folder made absolute, with links, "." and
// ".." resolved as far as it exists (one lookup per folder), then the file's name. Two outputs
// spelled differently (a pattern and a plain name, %d and %01d, a linked folder, absolute and
// relative) are the same file exactly when these agree.
class ResolvedFiles {
public:
    std::string operator()(const std::string& file) {
        const fs::path path = fs::path(file).is_absolute() ? fs::path(file) : working_folder_ / file;
        auto [folder, added] = folders_.try_emplace(path.parent_path().string());
        if (added) {
            std::error_code error;
            const fs::path canonical = fs::weakly_canonical(path.parent_path(), error);
            folder->second = error ? path.parent_path().lexically_normal().string() : canonical.string();
        }
        return (fs::path(folder->second) / path.filename()).string();
    }

private:
    const fs::path working_folder_ = fs::current_path();
    std::map<std::string, std::string> folders_;
};

// Fails at the first job with a frame that an earlier job writes too, naming both.
void outputs_overlap(const std::vector<BatchJob>& jobs, const scene::JsonPlace& file) {
    struct Frame {
        size_t job;
        uint32_t index;
    };
    ResolvedFiles resolved;
    const auto file_of = [&](const Frame& frame) {
        const BatchJob& job = jobs[frame.job];
        return resolved(FrameOutput(job.options.output, job.options.frames, "").path(frame.index));
    };
    // Hashes of the files, each with the frames that hash to it; a hit is compared in full.
    std::unordered_multimap<size_t, Frame> written;
    for (size_t j = 0; j < jobs.size(); ++j) {
        const FrameOutput output(jobs[j].options.output, jobs[j].options.frames, "");
        for (uint32_t i = 0; i < jobs[j].options.frames; ++i) {
            const std::string name = resolved(output.path(i));
            const size_t hash = std::hash<std::string>{}(name);
            const auto [begin, end] = written.equal_range(hash);
            for (auto it = begin; it != end; ++it) {
                const Frame earlier = it->second;
                if (earlier.job == j || file_of(earlier) != name)
                    continue;
                const scene::JsonPlace at = file.key("jobs").index(j).key("output");
                if (jobs[j].options.frames == 1 && jobs[earlier.job].options.frames == 1)
                    at.fail("the same as jobs[" + std::to_string(earlier.job) + "]'s");
                const auto frame_of = [&](size_t job, uint32_t index) {
                    return jobs[job].options.frames == 1 ? std::string() : " (frame " + std::to_string(index) + ")";
                };
                at.fail("writes " + printable(name) + frame_of(j, i) + ", as jobs[" + std::to_string(earlier.job) + "] does" +
                        frame_of(earlier.job, earlier.index));
            }
            written.emplace(hash, Frame{j, i});
        }
    }
}

} // namespace

std::vector<BatchJob> parse_batch_file(const fs::path& path, const SceneOptions& base,
                                       const fs::path& output_dir) {
    std::optional<base::InputFile> in = base::InputFile::open(path);
    std::vector<uint8_t> bytes;
    if (!in || in->size() > MAX_FILE_BYTES || !in->read_all(bytes))
        throw base::InputError(path.string() + (in && in->size() > MAX_FILE_BYTES
                                                    ? ": file too large for a job file (16 MiB at most)"
                                                    : ": cannot read file"));
    const std::string text(bytes.begin(), bytes.end());
    const Folders folders{path.parent_path(), output_dir};
    const scene::JsonPlace file(path.string());
    const json root = scene::parse_json_document(text, path.string(), MAX_NESTING);
    file.known_keys(file.object(root), {"version", "defaults", "jobs"});
    file.key("version").require(root.contains("version") && root["version"] == BATCH_FILE_VERSION,
                                "must be 1");
    file.key("jobs").require(root.contains("jobs") && root["jobs"].is_array() && !root["jobs"].empty(),
                             "must be a non-empty array of jobs");

    BatchJob defaults;
    defaults.options = base;
    if (root.contains("defaults"))
        read_fields(root["defaults"], file.key("defaults"), folders, defaults);
    std::vector<BatchJob> jobs;
    uint64_t frames = 0;
    for (size_t i = 0; i < root["jobs"].size(); ++i) {
        const scene::JsonPlace output = file.key("jobs").index(i).key("output");
        BatchJob job = defaults;
        read_fields(root["jobs"][i], file.key("jobs").index(i), folders, job);
        if (job.options.output.empty())
            output.fail("missing (each job needs its own output)");
        check_as_field(output, [&] { FrameOutput(job.options.output, job.options.frames, ""); });
        frames += job.options.frames;
        if (frames > MAX_BATCH_FRAMES)
            file.key("jobs").index(i).fail("the jobs up to here have " + std::to_string(frames) +
                                           " frames, more than a job file may (" +
                                           std::to_string(MAX_BATCH_FRAMES) + ")");
        jobs.push_back(std::move(job));
    }
    outputs_overlap(jobs, file);
    return jobs;
}

} // namespace app
