// The PNG chunk-table check that keeps stb_image from allocating what a file only claims.
#include <gtest/gtest.h>

#include "image/png_chunks.h"

namespace {

std::vector<uint8_t> png_with_chunk(uint32_t claimed_length, size_t actual_length, bool end = true) {
    std::vector<uint8_t> bytes(image::PNG_SIGNATURE.begin(), image::PNG_SIGNATURE.end());
    auto chunk = [&](const char* type, uint32_t length, size_t data) {
        for (int shift : {24, 16, 8, 0})
            bytes.push_back(uint8_t(length >> shift));
        bytes.insert(bytes.end(), type, type + 4);
        bytes.insert(bytes.end(), data + 4, 0); // data and CRC
    };
    chunk("IDAT", claimed_length, actual_length);
    if (end)
        chunk("IEND", 0, 0);
    return bytes;
}

TEST(PngChunks, ChunksThatFitPass) {
    EXPECT_TRUE(image::png_chunks_fit(png_with_chunk(100, 100)));
}

TEST(PngChunks, ALengthPastTheEndFails) {
    EXPECT_FALSE(image::png_chunks_fit(png_with_chunk(0x7fffffff, 100)));
    EXPECT_FALSE(image::png_chunks_fit(png_with_chunk(0xffffffff, 100, false)));
}

TEST(PngChunks, OtherDataPassesUnchanged) {
    std::vector<uint8_t> jpeg = {0xff, 0xd8, 0xff, 0xe0, 1, 2, 3};
    EXPECT_FALSE(image::is_png(jpeg));
    EXPECT_TRUE(image::png_chunks_fit(jpeg));
}

} // namespace
