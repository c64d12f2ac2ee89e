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
#include "app/exit_codes.h"
#include "base/input_error.h"
#include "image/image_compare.h"
#include "image/image_file.h"

namespace app {
namespace {

struct DiffOptions {
    std::string a;
    std::string b;
    std::string heatmap;
    uint32_t threshold = 3;
    std::optional<uint32_t> max_channel;
    std::optional<uint64_t> max_bad_pixels;
    std::optional<double> max_bad_share;
    std::optional<double> min_psnr;
    std::optional<double> min_ssim;
    bool json = false;
};

struct Verdict {
    std::vector<std::string> failures; // one entry per threshold not met, e.g. "max-channel: 12 > 3"
    bool pass() const { return failures.empty(); }
};

std::string format_number(double value) {
    if (std::isinf(value)) {
        return "inf";
    }
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", value);
    return text;
}

bool any_threshold_given(const DiffOptions& options) {
    return options.max_channel || options.max_bad_pixels || options.max_bad_share || options.min_psnr ||
           options.min_ssim;
}

// With no threshold flag the images must be identical.
std::optional<uint32_t> effective_max_channel(const DiffOptions& options) {
    return any_threshold_given(options) ? options.max_channel : std::optional<uint32_t>(0);
}

// Alpha counts under --max-channel too: a rendered frame's alpha is part of what it writes.
Verdict judge(const image::CompareMetrics& m, const DiffOptions& options) {
    Verdict verdict;
    const auto check = [&](bool ok, const std::string& flag, double value, const char* relation,
                           double limit) {
        if (!ok) {
            verdict.failures.push_back(flag + ": " + format_number(value) + " " + relation + " " +
                                       format_number(limit));
        }
    };
    if (const std::optional<uint32_t> max_channel = effective_max_channel(options)) {
        const uint32_t largest = std::max(m.max_rgb_diff, m.max_alpha_diff);
        check(largest <= *max_channel, "max-channel", largest, ">", *max_channel);
    }
    if (options.max_bad_pixels) {
        check(m.bad_pixels <= *options.max_bad_pixels, "max-bad-pixels", static_cast<double>(m.bad_pixels),
              ">", static_cast<double>(*options.max_bad_pixels));
    }
    if (options.max_bad_share) {
        check(m.bad_share <= *options.max_bad_share, "max-bad-share", m.bad_share, ">",
              *options.max_bad_share);
    }
    if (options.min_psnr) {
        check(m.psnr_db >= *options.min_psnr, "min-psnr", m.psnr_db, "<", *options.min_psnr);
    }
    if (options.min_ssim) {
        check(m.ssim >= *options.min_ssim, "min-ssim", m.ssim, "<", *options.min_ssim);
    }
    return verdict;
}

// Unset thresholds are null, so the schema is the same whichever flags were given.
template <typename T> nlohmann::json optional_json(const std::optional<T>& value) {
    return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

void print_json(const image::CompareMetrics& m, const image::Rgba8Image& a, const DiffOptions& options,
                const Verdict& verdict) {
    nlohmann::json out = {
        {"a", options.a},
        {"b", options.b},
        {"width", a.width},
        {"height", a.height},
        {"max_channel_diff", m.max_rgb_diff},
        {"max_alpha_diff", m.max_alpha_diff},
        {"bad_pixel_threshold", options.threshold},
        {"bad_pixels", m.bad_pixels},
        {"bad_share", m.bad_share},
        {"rmse", m.rmse},
        {"psnr_db", std::isinf(m.psnr_db) ? nlohmann::json(nullptr) : nlohmann::json(m.psnr_db)},
        {"ssim", m.ssim},
        {"thresholds",
         {{"max_channel", optional_json(effective_max_channel(options))},
          {"max_bad_pixels", optional_json(options.max_bad_pixels)},
          {"max_bad_share", optional_json(options.max_bad_share)},
          {"min_psnr", optional_json(options.min_psnr)},
          {"min_ssim", optional_json(options.min_ssim)}}},
        {"failed", verdict.failures},
        {"pass", verdict.pass()},
    };
    std::cout << out.dump(2) << '\n';
}

void print_text(const image::CompareMetrics& m, const image::Rgba8Image& a, const DiffOptions& options,
                const Verdict& verdict) {
    std::cout << "size: " << a.width << "x" << a.height << '\n'
              << "max channel diff (RGB): " << m.max_rgb_diff << '\n'
              << "max alpha diff: " << m.max_alpha_diff << '\n'
              << "bad pixels (diff > " << options.threshold << "): " << m.bad_pixels << " ("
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

int run_diff(const DiffOptions& options) {
    const image::Rgba8Image a = image::read_png(options.a);
    const image::Rgba8Image b = image::read_png(options.b);
    if (a.width != b.width || a.height != b.height) {
        throw base::InputError(
            options.a + " and " + options.b + " differ in size: " + std::to_string(a.width) + "x" +
            std::to_string(a.height) + " vs " + std::to_string(b.width) + "x" + std::to_string(b.height));
    }
    const image::CompareMetrics metrics = image::compare_images(a, b, options.threshold);
    if (!options.heatmap.empty()) {
        image::write_png(options.heatmap, image::difference_heatmap(a, b));
    }
    const Verdict verdict = judge(metrics, options);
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
        "diff", "Compare two PNG images: exit 0 within the thresholds, 1 if they differ, 2 on bad input. "
                "With no threshold flags the images must be identical.");
    command->add_option("A", options->a, "First image (PNG)")->required();
    command->add_option("B", options->b, "Second image (PNG), same size")->required();
    command->add_option("--heatmap", options->heatmap,
                        "Write a false-colour PNG of the per-pixel difference (black: equal; blue to red: "
                        "1 to 255, log scale)");
    command
        ->add_option("--threshold", options->threshold,
                     "Channel difference above which a pixel counts as bad (default 3)")
        ->check(CLI::Range(0, 255));
    command->add_option("--max-channel", options->max_channel, "Largest allowed difference in any channel")
        ->check(CLI::Range(0, 255));
    command->add_option("--max-bad-pixels", options->max_bad_pixels, "Most bad pixels allowed");
    command
        ->add_option("--max-bad-share", options->max_bad_share, "Largest allowed share of bad pixels, 0..1")
        ->check(CLI::Range(0.0, 1.0));
    command->add_option("--min-psnr", options->min_psnr, "Lowest allowed PSNR in dB (identical: infinite)");
    command->add_option("--min-ssim", options->min_ssim, "Lowest allowed mean SSIM, up to 1")
        ->check(CLI::Range(-1.0, 1.0));
    command->add_flag("--json", options->json, "Print one JSON object instead of text");
    command->callback([options, &selected] { selected = [options] { return run_diff(*options); }; });
}

} // namespace app
