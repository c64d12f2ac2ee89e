#include "image/image_compare.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>
#include <vector>

namespace image {
namespace {

// Wang et al. 2004: 11x11 circular-symmetric Gaussian, sigma 1.5; K1 = 0.01, K2 = 0.03, L = 255.
constexpr int SSIM_RADIUS = 5;
constexpr double SSIM_SIGMA = 1.5;
constexpr double SSIM_C1 = (0.01 * 255.0) * (0.01 * 255.0);
constexpr double SSIM_C2 = (0.03 * 255.0) * (0.03 * 255.0);

using Kernel = std::array<double, 2 * SSIM_RADIUS + 1>;

void check_same_size(const Rgba8Image& a, const Rgba8Image& b) {
    if (a.width != b.width || a.height != b.height) {
        throw std::invalid_argument("image comparison: the images differ in size");
    }
    const size_t size = size_t{a.width} * a.height * 4;
    if (a.pixels.size() != size || b.pixels.size() != size) {
        throw std::invalid_argument("image comparison: pixel buffer does not match the image size");
    }
}

uint32_t channel_diff(uint8_t x, uint8_t y) {
    return x > y ? x - y : y - x;
}

uint32_t pixel_max_diff(const uint8_t* p, const uint8_t* q) {
    return std::max({channel_diff(p[0], q[0]), channel_diff(p[1], q[1]), channel_diff(p[2], q[2]),
                     channel_diff(p[3], q[3])});
}

Kernel gaussian_kernel() {
    Kernel kernel{};
    double sum = 0.0;
    for (int k = -SSIM_RADIUS; k <= SSIM_RADIUS; ++k) {
        sum += std::exp(-(k * k) / (2.0 * SSIM_SIGMA * SSIM_SIGMA));
    }
    for (int k = -SSIM_RADIUS; k <= SSIM_RADIUS; ++k) {
        kernel[k + SSIM_RADIUS] = std::exp(-(k * k) / (2.0 * SSIM_SIGMA * SSIM_SIGMA)) / sum;
    }
    return kernel;
}

// 1 / (the kernel weights that fall inside a line of n samples), per position: the clipped
// window's renormalisation. The 2D window is separable, and so is its clipped weight sum.
std::vector<double> inverse_window_sums(int64_t n, const Kernel& kernel) {
    std::vector<double> result(n);
    for (int64_t i = 0; i < n; ++i) {
        double sum = 0.0;
        for (int64_t k = std::max<int64_t>(-SSIM_RADIUS, -i); k <= std::min<int64_t>(SSIM_RADIUS, n - 1 - i);
             ++k) {
            sum += kernel[k + SSIM_RADIUS];
        }
        result[i] = 1.0 / sum;
    }
    return result;
}

// Gaussian-weighted local mean of `plane`, in place. Loops run over k outside and x inside so
// the inner loops are plain multiply-adds over contiguous doubles, which compilers vectorise.
void blur(std::span<double> plane, std::span<double> scratch, int64_t width, int64_t height,
          const Kernel& kernel, std::span<const double> inverse_x, std::span<const double> inverse_y) {
    for (int64_t y = 0; y < height; ++y) {
        const double* in = plane.data() + y * width;
        double* out = scratch.data() + y * width;
        std::fill(out, out + width, 0.0);
        for (int64_t k = -SSIM_RADIUS; k <= SSIM_RADIUS; ++k) {
            const double weight = kernel[k + SSIM_RADIUS];
            const int64_t first = std::max<int64_t>(0, -k);
            const int64_t last = std::min(width, width - k);
            for (int64_t x = first; x < last; ++x) {
                out[x] += weight * in[x + k];
            }
        }
        for (int64_t x = 0; x < width; ++x) {
            out[x] *= inverse_x[x];
        }
    }
    for (int64_t y = 0; y < height; ++y) {
        double* out = plane.data() + y * width;
        std::fill(out, out + width, 0.0);
        for (int64_t k = std::max<int64_t>(-SSIM_RADIUS, -y);
             k <= std::min<int64_t>(SSIM_RADIUS, height - 1 - y); ++k) {
            const double weight = kernel[k + SSIM_RADIUS];
            const double* in = scratch.data() + (y + k) * width;
            for (int64_t x = 0; x < width; ++x) {
                out[x] += weight * in[x];
            }
        }
        const double inverse = inverse_y[y];
        for (int64_t x = 0; x < width; ++x) {
            out[x] *= inverse;
        }
    }
}

std::vector<double> luma(const Rgba8Image& image) {
    std::vector<double> result(size_t{image.width} * image.height);
    for (size_t i = 0; i < result.size(); ++i) {
        const uint8_t* p = &image.pixels[i * 4];
        result[i] = 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
    }
    return result;
}

// Blue, green, yellow, red at equal steps of log(d) / log(255); index 0 (no difference) is black.
std::array<std::array<uint8_t, 4>, 256> make_heatmap_palette() {
    constexpr std::array<std::array<double, 3>, 4> stops = {
        {{0, 0, 255}, {0, 255, 0}, {255, 255, 0}, {255, 0, 0}}};
    std::array<std::array<uint8_t, 4>, 256> palette{};
    palette[0] = {0, 0, 0, 255};
    for (int d = 1; d < 256; ++d) {
        const double position = 3.0 * std::log(d) / std::log(255.0);
        const int segment = std::min(static_cast<int>(position), 2);
        const double f = position - segment;
        for (int c = 0; c < 3; ++c) {
            const double value = stops[segment][c] + f * (stops[segment + 1][c] - stops[segment][c]);
            palette[d][c] = static_cast<uint8_t>(std::lround(value));
        }
        palette[d][3] = 255;
    }
    return palette;
}

} // namespace

CompareMetrics compare_images(const Rgba8Image& a, const Rgba8Image& b, uint32_t bad_pixel_threshold) {
    check_same_size(a, b);
    CompareMetrics metrics;
    const size_t count = size_t{a.width} * a.height;
    uint64_t squared_error = 0;
    for (size_t i = 0; i < count; ++i) {
        const uint8_t* p = &a.pixels[i * 4];
        const uint8_t* q = &b.pixels[i * 4];
        const uint32_t r = channel_diff(p[0], q[0]);
        const uint32_t g = channel_diff(p[1], q[1]);
        const uint32_t bl = channel_diff(p[2], q[2]);
        metrics.max_rgb_diff = std::max({metrics.max_rgb_diff, r, g, bl});
        metrics.max_alpha_diff = std::max(metrics.max_alpha_diff, channel_diff(p[3], q[3]));
        if (pixel_max_diff(p, q) > bad_pixel_threshold) {
            ++metrics.bad_pixels;
        }
        squared_error += r * r + g * g + bl * bl;
    }
    if (count > 0) {
        metrics.bad_share = static_cast<double>(metrics.bad_pixels) / static_cast<double>(count);
        metrics.rmse = std::sqrt(static_cast<double>(squared_error) / (3.0 * static_cast<double>(count)));
    }
    metrics.psnr_db = metrics.rmse == 0.0 ? std::numeric_limits<double>::infinity()
                                          : 20.0 * std::log10(255.0 / metrics.rmse);
    // Identical pixels have an SSIM of exactly 1; skipping the windows makes comparing a folder of
    // passing goldens several times faster.
    metrics.ssim = a.pixels == b.pixels ? 1.0 : mean_ssim(a, b);
    return metrics;
}

double mean_ssim(const Rgba8Image& a, const Rgba8Image& b) {
    check_same_size(a, b);
    const int64_t width = a.width;
    const int64_t height = a.height;
    const size_t count = size_t{a.width} * a.height;
    if (count == 0) {
        return 1.0;
    }
    // Local moments from local means of x, y, x^2, y^2 and xy (variance = E[x^2] - E[x]^2).
    std::vector<double> mean_a = luma(a);
    std::vector<double> mean_b = luma(b);
    std::vector<double> mean_aa(count);
    std::vector<double> mean_bb(count);
    std::vector<double> mean_ab(count);
    for (size_t i = 0; i < count; ++i) {
        mean_aa[i] = mean_a[i] * mean_a[i];
        mean_bb[i] = mean_b[i] * mean_b[i];
        mean_ab[i] = mean_a[i] * mean_b[i];
    }
    const Kernel kernel = gaussian_kernel();
    const std::vector<double> inverse_x = inverse_window_sums(width, kernel);
    const std::vector<double> inverse_y = inverse_window_sums(height, kernel);
    std::vector<double> scratch(count);
    for (std::vector<double>* plane : {&mean_a, &mean_b, &mean_aa, &mean_bb, &mean_ab}) {
        blur(*plane, scratch, width, height, kernel, inverse_x, inverse_y);
    }

    double sum = 0.0;
    for (size_t i = 0; i < count; ++i) {
        const double mu_a = mean_a[i];
        const double mu_b = mean_b[i];
        const double variance_a = mean_aa[i] - mu_a * mu_a;
        const double variance_b = mean_bb[i] - mu_b * mu_b;
        const double covariance = mean_ab[i] - mu_a * mu_b;
        sum += ((2.0 * mu_a * mu_b + SSIM_C1) * (2.0 * covariance + SSIM_C2)) /
               ((mu_a * mu_a + mu_b * mu_b + SSIM_C1) * (variance_a + variance_b + SSIM_C2));
    }
    return sum / static_cast<double>(count);
}

Rgba8Image difference_heatmap(const Rgba8Image& a, const Rgba8Image& b) {
    check_same_size(a, b);
    static const std::array<std::array<uint8_t, 4>, 256> palette = make_heatmap_palette();
    Rgba8Image heatmap{a.width, a.height, std::vector<uint8_t>(a.pixels.size())};
    for (size_t i = 0; i < a.pixels.size(); i += 4) {
        const auto& colour = palette[pixel_max_diff(&a.pixels[i], &b.pixels[i])];
        std::copy(colour.begin(), colour.end(), heatmap.pixels.begin() + static_cast<std::ptrdiff_t>(i));
    }
    return heatmap;
}

} // namespace image
