// What `vkphong diff EXPECTED_DIR ACTUAL_DIR` writes: a text summary, JSON for scripts, JUnit XML
// for CI systems and one HTML page for people (docs/command-line.md, "vkphong diff").
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "app/dir_diff.h"

namespace app {

struct DirectoryDiff {
    std::string expected; // the folders as given
    std::string actual;
    DiffThresholds thresholds;
    std::vector<PairResult> results; // sorted by path
};

// One line per image that did not pass ("FAIL path: reasons"), then the counts.
std::string text_summary(const DirectoryDiff& diff);
// {expected, actual, thresholds, summary{...}, images[{path, status, failed, metrics}], pass}.
std::string json_summary(const DirectoryDiff& diff);
// One <testcase> per image: <failure> for a failed, missing or extra image, <error> for an error.
std::string junit_xml(const DirectoryDiff& diff);
// Failures first, each with expected, actual and heatmap side by side, a flicker toggle and the
// metrics; passes as thumbnails below. Images are referenced in `images_folder` (beside the page;
// laid out by compare_directories' ReportImages), nothing from the network.
std::string html_report(const DirectoryDiff& diff, const std::string& images_folder);

// The folder of a report's images: "report_files" for report.html, beside it.
std::filesystem::path report_images_folder(const std::filesystem::path& report);

} // namespace app
