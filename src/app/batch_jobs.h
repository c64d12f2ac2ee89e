// The job file of `vkphong batch` (JSON, version 1; docs/batch-file.md): defaults shared by all
// jobs, then the jobs. Each job becomes the same SceneOptions `render` builds from its command
// line, so a job's output is the one `vkphong render` gives for the same settings.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "app/scene_options.h"

namespace app {

struct BatchJob {
    SceneOptions options; // model and scene resolved against the job file's folder, output against
                          // the output folder
};

// `base`: the batch command's own options (device, validation, ...) every job starts from.
// Throws base::InputError "FILE: jobs[3].size: problem" for bad input.
std::vector<BatchJob> parse_batch_file(const std::filesystem::path& path, const SceneOptions& base,
                                       const std::filesystem::path& output_dir);

} // namespace app
