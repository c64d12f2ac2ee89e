// `vkphong diff A.png B.png`: the image comparison CI uses against golden images.
//
// Thresholds: each flag given is one test the comparison must pass. With none given, the images
// must be identical (as if --max-channel 0), so a bare `diff` never passes a changed image.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/diff_reports.h"
#include "app/diff_thresholds.h"
#include "app/dir_diff.h"
#include "app/exit_codes.h"
#include "app/printable.h"
#include "base/input_error.h"
#include "base/output_file.h"
#include "image/image_compare.h"
#include "image/image_file.h"

namespace app {
namespace {

struct DiffOptions {
    std::string a;
    std::string b;                   // the second image, or the first actual folder
    std::vector<std::string> actual; // every positional after A: one image or one or more folders
    std::string heatmap;
    DiffThresholds thresholds;
    bool json = false;
    std::string junit;  // folder mode only
    std::string report; // folder mode only
};

struct Verdict {
    std::vector<std::string> failures; // one entry per threshold not met, e.g. "max-channel: 12 > 3"
    bool pass() const { return failures.empty(); }
};

void print_json(const image::CompareMetrics& m, const image::Rgba8Image& a, const DiffOptions& options,
                const Verdict& verdict) {
    nlohmann::json out = metrics_json(m, a.width, a.height, options.thresholds);
    out["a"] = options.a;
    out["b"] = options.b;
    out["thresholds"] = thresholds_json(options.thresholds);
    out["failed"] = verdict.failures;
    out["pass"] = verdict.pass();
    std::cout << dump_json(out) << '\n';
}

void print_text(const image::CompareMetrics& m, const image::Rgba8Image& a, const DiffOptions& options,
                const Verdict& verdict) {
    std::cout << "size: " << a.width << "x" << a.height << '\n'
              << "max channel diff (RGB): " << m.max_rgb_diff << '\n'
              << "max alpha diff: " << m.max_alpha_diff << '\n'
              << "bad pixels (diff > " << options.thresholds.threshold << "): " << m.bad_pixels << " ("
              << format_number(100.0 * m.bad_share) << "%)\n"
              << "RMSE: " << format_number(m.rmse) << '\n'
              << "PSNR: " << format_number(m.psnr_db) << " dB\n"
              << "SSIM: " << format_number(m.ssim) << '\n';
    if (verdict.pass()) {
        std::cout << "PASS\n";
        return;
    }
    std::cout << "FAIL:";
    for (size_t i = 0; i < verdict.failures.size(); ++i) {
        std::cout << (i == 0 ? " " : ", ") << verdict.failures[i];
    }
    std::cout << '\n';
}

void write_text_file(const std::string& path, const std::string& text) {
    base::OutputFile file(path);
    file.write({reinterpret_cast<const uint8_t*>(text.data()), text.size()});
    file.commit();
}

int run_directory_diff(const DiffOptions& options) {
    if (!options.heatmap.empty())
        throw base::InputError("--heatmap: only for a pair of images; with folders, --report shows the heatmaps");
    std::optional<ReportImages> report_images;
    if (!options.report.empty())
        report_images = ReportImages{report_images_folder(options.report)};
    std::string actual_names;
    for (const std::string& folder : options.actual)
        actual_names += (actual_names.empty() ? "" : " ") + folder;
    const std::vector<std::filesystem::path> actual(options.actual.begin(), options.actual.end());
    DirectoryDiff diff{options.a, actual_names, options.thresholds,
                       compare_directories(options.a, actual, options.thresholds, report_images)};
    if (!options.junit.empty())
        write_text_file(options.junit, junit_xml(diff));
    if (report_images)
        write_text_file(options.report, html_report(diff, report_images->folder.filename().string()));
    std::cout << (options.json ? json_summary(diff) : text_summary(diff));
    // As in pair mode, an image that cannot be read is bad input: one error line, exit 2.
    const auto unreadable = std::count_if(diff.results.begin(), diff.results.end(), [](const PairResult& r) {
        return r.status == PairResult::Status::Error;
    });
    if (unreadable > 0) {
        const auto first = std::find_if(diff.results.begin(), diff.results.end(), [](const PairResult& r) {
            return r.status == PairResult::Status::Error;
        });
        std::cerr << "error: " << first->failures.front() << " (1 of " << unreadable << " unreadable images)\n";
    }
    return directory_exit_code(diff.results);
}

int run_diff(DiffOptions options) {
    options.b = options.actual.front();
    if (options.actual.size() > 1) {
        if (!std::filesystem::is_directory(options.a))
            throw base::InputError(options.a + ": not a folder (with several actual folders the first argument "
                                               "is the folder of expected images)");
        return run_directory_diff(options);
    }
    if (std::filesystem::is_directory(options.a) && std::filesystem::is_directory(options.b))
        return run_directory_diff(options);
    if (!options.junit.empty() || !options.report.empty())
        throw base::InputError(std::string(options.junit.empty() ? "--report" : "--junit") +
                               ": only for two folders (EXPECTED_DIR ACTUAL_DIR)");
    // The heatmap is written through the output rules, which would replace an input in place.
    for (const std::string& input : {options.a, options.b}) {
        std::error_code error;
        if (!options.heatmap.empty() && std::filesystem::equivalent(options.heatmap, input, error))
            throw base::InputError("--heatmap: " + options.heatmap + " is " + input +
                                   ", one of the images compared");
    }
    const image::Rgba8Image a = image::read_png(options.a);
    const image::Rgba8Image b = image::read_png(options.b);
    if (a.width != b.width || a.height != b.height) {
        throw base::InputError(
            options.a + " and " + options.b + " differ in size: " + std::to_string(a.width) + "x" +
            std::to_string(a.height) + " vs " + std::to_string(b.width) + "x" + std::to_string(b.height));
    }
    const image::CompareMetrics metrics = image::compare_images(a, b, options.thresholds.threshold);
    if (!options.heatmap.empty()) {
        image::write_png(options.heatmap, image::difference_heatmap(a, b));
    }
    const Verdict verdict{judge(metrics, options.thresholds)};
    if (options.json) {
        print_json(metrics, a, options, verdict);
    } else {
        print_text(metrics, a, options, verdict);
    }
    return verdict.pass() ? EXIT_OK : EXIT_IMAGES_DIFFER;
}

} // namespace

void register_diff_command(CLI::App& root, CommandAction& selected) {
    auto options = std::make_shared<DiffOptions>();
    CLI::App* command = root.add_subcommand(
        "diff", "Compare two PNG images, or folders of them paired by relative path: exit 0 within the "
                "thresholds, 1 if they differ (or an image is on one side only), 2 on bad input. "
                "With no threshold flags the images must be identical.");
    command->add_option("A", options->a, "First image (PNG), or the folder of expected images")->required();
    command->add_option("B", options->actual,
                        "Second image (PNG), same size, or the folder of actual images; several folders "
                        "(the shards of a batch) are compared as their union, each image in exactly one")
        ->required();
    command->add_option("--heatmap", options->heatmap,
                        "Write a false-colour PNG of the per-pixel difference (black: equal; blue to red: "
                        "1 to 255, log scale)");
    add_threshold_options(*command, options->thresholds);
    command->add_flag("--json", options->json, "Print one JSON object instead of text");
    command->add_option("--junit", options->junit, "Folders: write JUnit XML, one testcase per image");
    command->add_option("--report", options->report,
                        "Folders: write an HTML report (failures first, with heatmaps); its images go in "
                        "the folder NAME_files beside it");
    command->callback([options, &selected] { selected = [options] { return run_diff(*options); }; });
}

} // namespace app
