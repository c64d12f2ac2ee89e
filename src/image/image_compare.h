// Comparing two images of equal size: error metrics for golden-image tests, and a heatmap.
#pragma once
#include <cstdint>

#include "image/image_file.h"

namespace image {

struct CompareMetrics {
    uint32_t max_rgb_diff = 0;   // largest |a - b| over the R, G and B channels of all pixels
    uint32_t max_alpha_diff = 0; // the same for alpha
    uint64_t bad_pixels = 0;     // pixels whose largest channel difference (alpha included) > threshold
    double bad_share = 0.0;      // bad_pixels / pixel count, 0..1
    double rmse = 0.0;           // root mean square error over R, G, B, on the 0..255 scale
    double psnr_db = 0.0;        // 20 log10(255 / rmse); +infinity when rmse == 0
    double ssim = 1.0;           // mean SSIM of the luma (Wang et al. 2004), see mean_ssim
};

// Throws std::invalid_argument when the sizes differ (callers report that to the user first).
CompareMetrics compare_images(const Rgba8Image& a, const Rgba8Image& b, uint32_t bad_pixel_threshold);

// Mean SSIM of the luma Y = 0.299 R + 0.587 G + 0.114 B (0..255). Window: the paper's 11x11
// Gaussian, sigma 1.5, evaluated at every pixel; near the borders the window is cut to the image
// and its weights renormalised, so every pixel counts equally and tiny images work too.
double mean_ssim(const Rgba8Image& a, const Rgba8Image& b);

// False colour of each pixel's largest channel difference (alpha included): black when equal,
// then blue, green, yellow, red on a log scale, so a difference of 1 is already plainly blue.
Rgba8Image difference_heatmap(const Rgba8Image& a, const Rgba8Image& b);

} // namespace image
