#include "app/diff_thresholds.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

namespace app {
namespace {

bool any_threshold_given(const DiffThresholds& t) {
    return t.max_channel || t.max_bad_pixels || t.max_bad_share || t.min_psnr || t.min_ssim;
}

// With no threshold flag the images must be identical.
std::optional<uint32_t> effective_max_channel(const DiffThresholds& t) {
    return any_threshold_given(t) ? t.max_channel : std::optional<uint32_t>(0);
}

// Unset thresholds are null, so the schema is the same whichever flags were given.
template <typename T> nlohmann::json optional_json(const std::optional<T>& value) {
    return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

} // namespace

void add_threshold_options(CLI::App& command, DiffThresholds& thresholds) {
    command
        .add_option("--threshold", thresholds.threshold,
                    "Channel difference above which a pixel counts as bad (default 3)")
        ->check(CLI::Range(0, 255));
    command.add_option("--max-channel", thresholds.max_channel, "Largest allowed difference in any channel")
        ->check(CLI::Range(0, 255));
    command.add_option("--max-bad-pixels", thresholds.max_bad_pixels, "Most bad pixels allowed");
    command
        .add_option("--max-bad-share", thresholds.max_bad_share, "Largest allowed share of bad pixels, 0..1")
        ->check(CLI::Range(0.0, 1.0));
    command.add_option("--min-psnr", thresholds.min_psnr, "Lowest allowed PSNR in dB (identical: infinite)");
    command.add_option("--min-ssim", thresholds.min_ssim, "Lowest allowed mean SSIM, up to 1")
        ->check(CLI::Range(-1.0, 1.0));
}

std::string format_number(double value) {
    if (std::isinf(value)) {
        return "inf";
    }
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", value);
    return text;
}

// Alpha counts under --max-channel too: a rendered frame's alpha is part of what it writes.
std::vector<std::string> judge(const image::CompareMetrics& m, const DiffThresholds& t) {
    std::vector<std::string> failures;
    const auto check = [&](bool ok, const std::string& flag, double value, const char* relation,
                           double limit) {
        if (!ok) {
            failures.push_back(flag + ": " + format_number(value) + " " + relation + " " + format_number(limit));
        }
    };
    if (const std::optional<uint32_t> max_channel = effective_max_channel(t)) {
        const uint32_t largest = std::max(m.max_rgb_diff, m.max_alpha_diff);
        check(largest <= *max_channel, "max-channel", largest, ">", *max_channel);
    }
    if (t.max_bad_pixels) {
        check(m.bad_pixels <= *t.max_bad_pixels, "max-bad-pixels", static_cast<double>(m.bad_pixels), ">",
              static_cast<double>(*t.max_bad_pixels));
    }
    if (t.max_bad_share) {
        check(m.bad_share <= *t.max_bad_share, "max-bad-share", m.bad_share, ">", *t.max_bad_share);
    }
    if (t.min_psnr) {
        check(m.psnr_db >= *t.min_psnr, "min-psnr", m.psnr_db, "<", *t.min_psnr);
    }
    if (t.min_ssim) {
        check(m.ssim >= *t.min_ssim, "min-ssim", m.ssim, "<", *t.min_ssim);
    }
    return failures;
}

nlohmann::json metrics_json(const image::CompareMetrics& m, uint32_t width, uint32_t height,
                            const DiffThresholds& t) {
    return {
        {"width", width},
        {"height", height},
        {"max_channel_diff", m.max_rgb_diff},
        {"max_alpha_diff", m.max_alpha_diff},
        {"bad_pixel_threshold", t.threshold},
        {"bad_pixels", m.bad_pixels},
        {"bad_share", m.bad_share},
        {"rmse", m.rmse},
        {"psnr_db", std::isinf(m.psnr_db) ? nlohmann::json(nullptr) : nlohmann::json(m.psnr_db)},
        {"ssim", m.ssim},
    };
}

nlohmann::json thresholds_json(const DiffThresholds& t) {
    return {{"max_channel", optional_json(effective_max_channel(t))},
            {"max_bad_pixels", optional_json(t.max_bad_pixels)},
            {"max_bad_share", optional_json(t.max_bad_share)},
            {"min_psnr", optional_json(t.min_psnr)},
            {"min_ssim", optional_json(t.min_ssim)}};
}

} // namespace app
