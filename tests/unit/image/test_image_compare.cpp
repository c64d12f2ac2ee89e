#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "image/image_compare.h"
#include "test_images.h"

namespace {

using image_test::filled_image;

constexpr double C1 = (0.01 * 255) * (0.01 * 255);

// SSIM of two flat images: no variance, so only the luminance term (2ab + C1) / (a^2 + b^2 + C1) remains.
double flat_ssim(double a, double b) {
    return (2 * a * b + C1) / (a * a + b * b + C1);
}

std::array<uint8_t, 4> pixel(const image::Rgba8Image& image, uint32_t x, uint32_t y) {
    const uint8_t* p = &image.pixels[(size_t{y} * image.width + x) * 4];
    return {p[0], p[1], p[2], p[3]};
}

TEST(ImageCompare, IdenticalImagesAreAPerfectMatch) {
    const image::Rgba8Image a = image_test::rendered_like_image(40, 30);
    const image::CompareMetrics m = image::compare_images(a, a, 0);
    EXPECT_EQ(m.max_rgb_diff, 0u);
    EXPECT_EQ(m.max_alpha_diff, 0u);
    EXPECT_EQ(m.bad_pixels, 0u);
    EXPECT_EQ(m.bad_share, 0.0);
    EXPECT_EQ(m.rmse, 0.0);
    EXPECT_EQ(m.psnr_db, std::numeric_limits<double>::infinity());
    EXPECT_EQ(m.ssim, 1.0);
}

TEST(ImageCompare, OneChannelOffByTenIn2x2) {
    const image::Rgba8Image a = filled_image(2, 2, 50, 60, 70);
    image::Rgba8Image b = a;
    b.pixels[4 * 3 + 1] = 70; // last pixel, green: +10
    const image::CompareMetrics m = image::compare_images(a, b, 3);
    EXPECT_EQ(m.max_rgb_diff, 10u);
    EXPECT_EQ(m.max_alpha_diff, 0u);
    EXPECT_EQ(m.bad_pixels, 1u);
    EXPECT_DOUBLE_EQ(m.bad_share, 0.25);
    const double rmse = std::sqrt(100.0 / 12.0); // one squared error of 100 over 4 pixels x 3 channels
    EXPECT_DOUBLE_EQ(m.rmse, rmse);
    EXPECT_DOUBLE_EQ(m.psnr_db, 20.0 * std::log10(255.0 / rmse));
    EXPECT_LT(m.ssim, 1.0);
}

TEST(ImageCompare, ThresholdIsStrict) {
    const image::Rgba8Image a = filled_image(2, 1, 0, 0, 0);
    image::Rgba8Image b = a;
    b.pixels[0] = 10;
    EXPECT_EQ(image::compare_images(a, b, 10).bad_pixels, 0u);
    EXPECT_EQ(image::compare_images(a, b, 9).bad_pixels, 1u);
}

TEST(ImageCompare, AlphaIsReportedApartButCountsAsBad) {
    const image::Rgba8Image a = filled_image(3, 3, 10, 20, 30, 255);
    image::Rgba8Image b = a;
    b.pixels[3] = 235;
    const image::CompareMetrics m = image::compare_images(a, b, 3);
    EXPECT_EQ(m.max_rgb_diff, 0u);
    EXPECT_EQ(m.max_alpha_diff, 20u);
    EXPECT_EQ(m.bad_pixels, 1u);
    EXPECT_EQ(m.rmse, 0.0); // RMSE, PSNR and SSIM look at colour only
    EXPECT_EQ(m.psnr_db, std::numeric_limits<double>::infinity());
    EXPECT_EQ(m.ssim, 1.0);
}

TEST(ImageCompare, SsimOfAConstantOffsetMatchesTheFormula) {
    // Grey +10 in every channel moves luma by exactly 10 (the weights sum to 1).
    const image::Rgba8Image a = filled_image(16, 12, 100, 100, 100);
    const image::Rgba8Image b = filled_image(16, 12, 110, 110, 110);
    EXPECT_NEAR(image::mean_ssim(a, b), flat_ssim(100, 110), 1e-5);
    EXPECT_NEAR(flat_ssim(100, 110), 0.995476, 1e-6);
}

TEST(ImageCompare, SsimWorksOnImagesSmallerThanTheWindow) {
    EXPECT_NEAR(image::mean_ssim(filled_image(1, 1, 0, 0, 0), filled_image(1, 1, 50, 50, 50)),
                flat_ssim(0, 50), 1e-5);
    EXPECT_NEAR(image::mean_ssim(filled_image(3, 1, 200, 200, 200), filled_image(3, 1, 180, 180, 180)),
                flat_ssim(200, 180), 1e-5);
}

TEST(ImageCompare, SsimFallsWithNoise) {
    const image::Rgba8Image a = image_test::rendered_like_image(64, 64, 1);
    const image::Rgba8Image b = image_test::rendered_like_image(64, 64, 2); // same shading, other noise
    const double ssim = image::mean_ssim(a, b);
    EXPECT_LT(ssim, 0.99);
    EXPECT_GT(ssim, 0.0);
    EXPECT_DOUBLE_EQ(ssim, image::mean_ssim(b, a));
    // Noise of the same strength on a flat image (no structure to hide it) scores lower.
    const image::Rgba8Image flat = filled_image(64, 64, 128, 128, 128);
    image::Rgba8Image noisy = flat;
    for (size_t i = 0; i < noisy.pixels.size(); i += 4) {
        noisy.pixels[i] = noisy.pixels[i + 1] = noisy.pixels[i + 2] =
            static_cast<uint8_t>(128 + (i / 4 % 7) - 3);
    }
    EXPECT_LT(image::mean_ssim(flat, noisy), 1.0);
}

TEST(ImageCompare, DifferentSizesAreRejected) {
    EXPECT_THROW(image::compare_images(filled_image(2, 2, 0, 0, 0), filled_image(2, 3, 0, 0, 0), 3),
                 std::invalid_argument);
    EXPECT_THROW(image::difference_heatmap(filled_image(2, 2, 0, 0, 0), filled_image(3, 2, 0, 0, 0)),
                 std::invalid_argument);
}

TEST(ImageCompare, HeatmapColours) {
    const image::Rgba8Image a = filled_image(4, 1, 0, 0, 0);
    image::Rgba8Image b = a;
    b.pixels[4 * 1 + 0] = 1;   // smallest difference
    b.pixels[4 * 2 + 2] = 16;  // log-scale midpoint
    b.pixels[4 * 3 + 1] = 255; // largest
    const image::Rgba8Image heatmap = image::difference_heatmap(a, b);
    ASSERT_EQ(heatmap.width, 4u);
    ASSERT_EQ(heatmap.height, 1u);
    EXPECT_EQ(pixel(heatmap, 0, 0), (std::array<uint8_t, 4>{0, 0, 0, 255}));
    EXPECT_EQ(pixel(heatmap, 1, 0), (std::array<uint8_t, 4>{0, 0, 255, 255}));
    EXPECT_EQ(pixel(heatmap, 2, 0), (std::array<uint8_t, 4>{128, 255, 0, 255}));
    EXPECT_EQ(pixel(heatmap, 3, 0), (std::array<uint8_t, 4>{255, 0, 0, 255}));
}

TEST(ImageCompare, HeatmapShowsAlphaDifferences) {
    const image::Rgba8Image a = filled_image(1, 1, 5, 5, 5, 255);
    const image::Rgba8Image b = filled_image(1, 1, 5, 5, 5, 0);
    EXPECT_EQ(pixel(image::difference_heatmap(a, b), 0, 0), (std::array<uint8_t, 4>{255, 0, 0, 255}));
}

} // namespace
