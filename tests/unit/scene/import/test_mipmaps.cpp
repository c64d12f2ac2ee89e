// CPU mip chains: sizes, box averages, and averaging sRGB data in linear light.
#include <gtest/gtest.h>

#include "scene/import/mipmaps.h"

namespace {

TEST(Mipmaps, ChainHoldsEveryLevelDownToOnePixel) {
    std::vector<uint8_t> image(size_t(8) * 2 * 4, 0);
    // 8x2 -> 4x1 -> 2x1 -> 1x1
    EXPECT_EQ(scene::build_mip_chain(image, 8, 2, false).size(), size_t(4 + 2 + 1) * 4);
    EXPECT_TRUE(scene::build_mip_chain(std::vector<uint8_t>(4, 0), 1, 1, false).empty());
    EXPECT_EQ(scene::mip_size(2048, 11), 1u);
    EXPECT_EQ(scene::mip_size(5, 3), 1u);
}

TEST(Mipmaps, LinearDataIsBoxAveragedWithRounding) {
    // 2x2: red channel 0, 10, 20, 31 -> 61 / 4 = 15.25 -> 15; alpha 255 everywhere.
    std::vector<uint8_t> image = {0, 0, 0, 255, 10, 0, 0, 255, 20, 0, 0, 255, 31, 0, 0, 255};
    base::PixelBytes chain = scene::build_mip_chain(image, 2, 2, false);
    ASSERT_EQ(chain.size(), 4u);
    EXPECT_EQ(chain[0], 15);
    EXPECT_EQ(chain[3], 255);
}

TEST(Mipmaps, SrgbDataIsAveragedInLinearLight) {
    // Black and white texels average to linear 0.5, which is sRGB code 188, not 128.
    std::vector<uint8_t> image = {0, 0, 0, 0, 255, 255, 255, 255, 0, 0, 0, 0, 255, 255, 255, 255};
    base::PixelBytes srgb = scene::build_mip_chain(image, 2, 2, true);
    base::PixelBytes linear = scene::build_mip_chain(image, 2, 2, false);
    EXPECT_EQ(srgb[0], 188);
    EXPECT_EQ(srgb[3], 128); // alpha stays linear
    EXPECT_EQ(linear[0], 128);
}

// An odd side keeps every texel: 3x1 -> 1x1 weighs the three texels by 1/3 each.
TEST(Mipmaps, OddSidesAverageEveryTexel) {
    std::vector<uint8_t> image = {0, 0, 0, 255, 30, 0, 0, 255, 90, 0, 0, 255};
    base::PixelBytes chain = scene::build_mip_chain(image, 3, 1, false);
    ASSERT_EQ(chain.size(), 4u);
    EXPECT_EQ(chain[0], 40);
}

} // namespace
