// `vkphong diff EXPECTED_DIR ACTUAL_DIR...`: the PNG files of the expected folder paired by
// relative path with those of one actual folder or the union of several (the shards of a batch),
// each pair judged as in pair mode; an image on one side only is a failure.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/diff_thresholds.h"
#include "image/image_compare.h"

namespace app {

struct PairResult {
    enum class Status { Pass, Fail, Missing, Extra, Error };
    std::string path; // relative, with '/' separators
    Status status = Status::Pass;
    std::optional<image::CompareMetrics> metrics; // for Pass and Fail
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<std::string> failures; // Fail: the thresholds missed; Missing/Extra/Error: one line why
    double seconds = 0;                // reading and comparing the pair
};

// "pass", "fail", "missing" (expected only), "extra" (actual only), "error" (a file that cannot be
// read, or sizes that differ: what pair mode calls bad input).
const char* status_name(PairResult::Status status);

// Where the report's images go: for each failure expected.png, actual.png and heatmap.png, for
// each pass a thumbnail, in `folder`/<index>/ (index: the result's position in the results).
struct ReportImages {
    std::filesystem::path folder;
};

// The results sorted by path. The pairs are compared on every hardware thread. Throws
// base::InputError when a folder cannot be listed; with several actual folders also when one is
// absent or holds no PNG, and when an image is in two of them (naming both).
std::vector<PairResult> compare_directories(const std::filesystem::path& expected,
                                            const std::vector<std::filesystem::path>& actual,
                                            const DiffThresholds& thresholds,
                                            const std::optional<ReportImages>& report_images);

// 0 all pass, 2 any error, else 1: pair mode's exit codes.
int directory_exit_code(const std::vector<PairResult>& results);

} // namespace app
