// The thresholds and metrics of `vkphong diff`, shared by its pair mode and its directory mode:
// the flags, the verdict on one pair, and the metrics as JSON and text.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/cli_fwd.h"
#include <nlohmann/json_fwd.hpp>

#include "image/image_compare.h"

namespace app {

struct DiffThresholds {
    uint32_t threshold = 3; // channel difference above which a pixel counts as bad
    std::optional<uint32_t> max_channel;
    std::optional<uint64_t> max_bad_pixels;
    std::optional<double> max_bad_share;
    std::optional<double> min_psnr;
    std::optional<double> min_ssim;
};

// --threshold, --max-channel, --max-bad-pixels, --max-bad-share, --min-psnr, --min-ssim.
void add_threshold_options(CLI::App& command, DiffThresholds& thresholds);

// One entry per threshold not met, e.g. "max-channel: 12 > 3"; empty: the pair passes. With no
// threshold flag given the images must be identical (as if --max-channel 0).
std::vector<std::string> judge(const image::CompareMetrics& metrics, const DiffThresholds& thresholds);

// "%.6g", or "inf".
std::string format_number(double value);

// The metrics' JSON keys (width, height, max_channel_diff, ..., ssim); an infinite PSNR is null.
nlohmann::json metrics_json(const image::CompareMetrics& metrics, uint32_t width, uint32_t height,
                            const DiffThresholds& thresholds);
// The thresholds in force, null for those not set.
nlohmann::json thresholds_json(const DiffThresholds& thresholds);

} // namespace app
