#include <array>
#include <fstream>
#include <iterator>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "base/input_error.h"
#include "image/image_file.h"
#include "test_images.h"

namespace {

using image_test::ScratchDir;

std::vector<uint8_t> file_bytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

// The PNG specification's CRC-32 (polynomial 0xEDB88320), so a forged header stays well-formed.
uint32_t png_crc(const uint8_t* data, size_t size) {
    uint32_t crc = 0xffffffffu;
    for (size_t i = 0; i < size; ++i) {
        crc ^= data[i];
        for (int bit = 0; bit < 8; ++bit) {
            crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
        }
    }
    return crc ^ 0xffffffffu;
}

void put_u32_be(uint8_t* out, uint32_t value) {
    for (int i = 0; i < 4; ++i) {
        out[i] = static_cast<uint8_t>(value >> (24 - 8 * i));
    }
}

// Expects read_png(path) to throw base::InputError whose message starts with `expected`.
void expect_read_error(const std::filesystem::path& path, const std::string& expected) {
    try {
        image::read_png(path);
        FAIL() << "no error for " << path;
    } catch (const base::InputError& error) {
        EXPECT_EQ(std::string(error.what()).rfind(expected, 0), 0u) << error.what();
    }
}

TEST(ImageFile, RoundTripKeepsEveryPixel) {
    ScratchDir dir;
    image::Rgba8Image original = image_test::rendered_like_image(37, 23);
    for (size_t i = 3; i < original.pixels.size(); i += 4) {
        original.pixels[i] = static_cast<uint8_t>(i * 7); // alpha must survive too
    }
    image::write_png(dir / "a.png", original);
    const image::Rgba8Image read = image::read_png(dir / "a.png");
    EXPECT_EQ(read.width, original.width);
    EXPECT_EQ(read.height, original.height);
    EXPECT_EQ(read.pixels, original.pixels);
}

TEST(ImageFile, RoundTripLargerThanOneIdatBuffer) {
    ScratchDir dir;
    const image::Rgba8Image original = image_test::rendered_like_image(700, 500, 7);
    image::write_png(dir / "big.png", original);
    EXPECT_EQ(image::read_png(dir / "big.png").pixels, original.pixels);
}

TEST(ImageFile, SameImageGivesSameBytes) {
    ScratchDir dir;
    const image::Rgba8Image original = image_test::rendered_like_image(64, 48);
    image::write_png(dir / "first.png", original);
    image::write_png(dir / "second.png", original);
    const std::vector<uint8_t> first = file_bytes(dir / "first.png");
    EXPECT_FALSE(first.empty());
    EXPECT_EQ(first, file_bytes(dir / "second.png"));
}

TEST(ImageFile, WriteLeavesOnlyTheTarget) {
    ScratchDir dir;
    image::write_png(dir / "only.png", image_test::filled_image(4, 4, 1, 2, 3));
    image::write_png(dir / "only.png", image_test::filled_image(2, 2, 9, 9, 9)); // replaces it
    std::vector<std::filesystem::path> entries(std::filesystem::directory_iterator(dir.path()), {});
    ASSERT_EQ(entries.size(), 1u);
    EXPECT_EQ(entries[0].filename(), "only.png");
    EXPECT_EQ(image::read_png(dir / "only.png").width, 2u);
}

TEST(ImageFile, WriteIntoMissingDirectoryThrowsInputError) {
    ScratchDir dir;
    EXPECT_THROW(image::write_png(dir / "missing" / "a.png", image_test::filled_image(1, 1, 0, 0, 0)),
                 base::InputError);
}

TEST(ImageFile, MissingFileCannotBeRead) {
    ScratchDir dir;
    expect_read_error(dir / "nothing.png", (dir / "nothing.png").string() + ": cannot read file");
}

TEST(ImageFile, TextFileIsNotAPng) {
    ScratchDir dir;
    write_bytes(dir / "text.png", {'h', 'e', 'l', 'l', 'o', '\n'});
    expect_read_error(dir / "text.png", (dir / "text.png").string() + ": not a PNG file");
    write_bytes(dir / "empty.png", {});
    expect_read_error(dir / "empty.png", (dir / "empty.png").string() + ": not a PNG file");
}

TEST(ImageFile, TruncatedPngIsCorrupt) {
    ScratchDir dir;
    image::write_png(dir / "whole.png", image_test::rendered_like_image(32, 32));
    std::vector<uint8_t> bytes = file_bytes(dir / "whole.png");
    bytes.resize(bytes.size() / 2);
    write_bytes(dir / "half.png", bytes);
    expect_read_error(dir / "half.png", (dir / "half.png").string() + ": corrupt PNG (");
    bytes.resize(12); // signature and part of the IHDR length
    write_bytes(dir / "header.png", bytes);
    expect_read_error(dir / "header.png", (dir / "header.png").string() + ": corrupt PNG (");
}

TEST(ImageFile, HugeDimensionsAreRefusedBeforeDecoding) {
    ScratchDir dir;
    image::write_png(dir / "small.png", image_test::filled_image(2, 2, 0, 0, 0));
    for (const auto& [width, height] :
         {std::pair<uint32_t, uint32_t>{20000, 20000}, {16385, 1}, {1, 16385}}) {
        std::vector<uint8_t> bytes = file_bytes(dir / "small.png");
        // Signature (8), IHDR length (4), then "IHDR" + 13 data bytes covered by the CRC.
        constexpr size_t type_offset = 12;
        put_u32_be(&bytes[type_offset + 4], width);
        put_u32_be(&bytes[type_offset + 8], height);
        put_u32_be(&bytes[type_offset + 17], png_crc(&bytes[type_offset], 17));
        write_bytes(dir / "huge.png", bytes);
        expect_read_error(dir / "huge.png", (dir / "huge.png").string() + ": image too large (" +
                                                std::to_string(width) + "x" + std::to_string(height));
    }
}

} // namespace
