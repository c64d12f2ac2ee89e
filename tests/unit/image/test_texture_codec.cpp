// Texture decoding (image/texture_codec.h): each codec's header and pixels, and data that must
// not decode (truncated, corrupt, a buffer of the wrong size). JPEGs are made here with
// libjpeg-turbo's encoder, PNGs with image's writer.
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>
#include <turbojpeg.h>

#include "image/texture_codec.h"
#include "test_images.h"

namespace {

std::vector<uint8_t> encode_jpeg(const image::Rgba8Image& image) {
    tjhandle handle = tjInitCompress();
    unsigned char* out = nullptr;
    unsigned long size = 0;
    int result = tjCompress2(handle, image.pixels.data(), int(image.width), int(image.width * 4), int(image.height),
                             TJPF_RGBA, &out, &size, TJSAMP_444, 100, 0);
    std::vector<uint8_t> bytes;
    if (result == 0)
        bytes.assign(out, out + size);
    tjFree(out);
    tjDestroy(handle);
    return bytes;
}

std::vector<uint8_t> encode_png(const image::Rgba8Image& image) {
    image_test::ScratchDir dir;
    image::write_png(dir / "image.png", image);
    std::ifstream in(dir / "image.png", std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<uint8_t> pixels_of(const image::TextureHeader& header) {
    return std::vector<uint8_t>(size_t(header.width) * header.height * 4);
}

TEST(TextureCodec, JpegDecodesCloseToItsSource) {
    image::Rgba8Image source = image_test::rendered_like_image(48, 32);
    std::vector<uint8_t> jpeg = encode_jpeg(source);
    ASSERT_FALSE(jpeg.empty());
    std::optional<image::TextureHeader> header = image::read_texture_header(jpeg, "");
    ASSERT_TRUE(header);
    EXPECT_EQ(header->codec, image::TextureCodec::Jpeg);
    EXPECT_EQ(header->width, 48u);
    EXPECT_EQ(header->height, 32u);
    std::vector<uint8_t> rgba = pixels_of(*header);
    ASSERT_TRUE(image::decode_texture(jpeg, *header, rgba));
    int worst = 0;
    for (size_t i = 0; i < rgba.size(); ++i) {
        if (i % 4 == 3)
            EXPECT_EQ(rgba[i], 255); // JPEG has no alpha: opaque
        else
            worst = std::max(worst, std::abs(int(rgba[i]) - int(source.pixels[i])));
    }
    EXPECT_LE(worst, 8); // quality 100, no chroma subsampling: only the DCT's rounding and the noise
}

TEST(TextureCodec, TruncatedJpegDoesNotDecode) {
    std::vector<uint8_t> jpeg = encode_jpeg(image_test::rendered_like_image(64, 64));
    jpeg.resize(jpeg.size() / 2);
    std::optional<image::TextureHeader> header = image::read_texture_header(jpeg, "");
    ASSERT_TRUE(header); // the header is whole; the pixels behind it are not
    std::vector<uint8_t> rgba = pixels_of(*header);
    EXPECT_FALSE(image::decode_texture(jpeg, *header, rgba));
    jpeg.resize(40);
    EXPECT_FALSE(image::read_texture_header(jpeg, ""));
}

TEST(TextureCodec, PngDecodesExactly) {
    image::Rgba8Image source = image_test::rendered_like_image(40, 24);
    source.pixels[3] = 7; // a translucent texel
    std::vector<uint8_t> png = encode_png(source);
    std::optional<image::TextureHeader> header = image::read_texture_header(png, "image/png");
    ASSERT_TRUE(header);
    EXPECT_EQ(header->codec, image::TextureCodec::Png);
    EXPECT_EQ(header->width, 40u);
    EXPECT_EQ(header->height, 24u);
    std::vector<uint8_t> rgba = pixels_of(*header);
    ASSERT_TRUE(image::decode_texture(png, *header, rgba));
    EXPECT_EQ(rgba, source.pixels);
}

TEST(TextureCodec, TruncatedOrCorruptPngDoesNotDecode) {
    std::vector<uint8_t> png = encode_png(image_test::rendered_like_image(64, 64));
    std::optional<image::TextureHeader> header = image::read_texture_header(png, "");
    ASSERT_TRUE(header);
    std::vector<uint8_t> rgba = pixels_of(*header);

    std::vector<uint8_t> corrupt = png;
    corrupt[corrupt.size() / 2] ^= 0x55; // inside the image data: its CRC no longer matches
    EXPECT_FALSE(image::decode_texture(corrupt, *header, rgba));

    png.resize(png.size() / 2);
    EXPECT_FALSE(image::decode_texture(png, *header, rgba));
    png.resize(20); // inside IHDR
    EXPECT_FALSE(image::read_texture_header(png, ""));
}

TEST(TextureCodec, BufferMustHoldExactlyTheImage) {
    std::vector<uint8_t> png = encode_png(image_test::filled_image(4, 4, 1, 2, 3));
    std::optional<image::TextureHeader> header = image::read_texture_header(png, "");
    ASSERT_TRUE(header);
    std::vector<uint8_t> small(4 * 4 * 4 - 1);
    EXPECT_FALSE(image::decode_texture(png, *header, small));
    image::TextureHeader claimed = *header;
    claimed.width = 8; // a size the data does not have
    std::vector<uint8_t> larger(8 * 4 * 4);
    EXPECT_FALSE(image::decode_texture(png, claimed, larger));
}

// stb_image skips 0xFF fill bytes before SOI and would decode such a file as JPEG; libjpeg-turbo,
// which is given every file that starts like a JPEG marker, refuses it.
TEST(TextureCodec, JpegWithFillBytesBeforeSoiReachesNoDecoder) {
    std::vector<uint8_t> jpeg = encode_jpeg(image_test::rendered_like_image(16, 16));
    ASSERT_FALSE(jpeg.empty());
    for (size_t fill : {1, 2, 7}) {
        std::vector<uint8_t> padded(fill, 0xFF);
        padded.insert(padded.end(), jpeg.begin(), jpeg.end());
        EXPECT_EQ(image::texture_codec(padded, ""), image::TextureCodec::Jpeg) << fill;
        EXPECT_FALSE(image::read_texture_header(padded, "")) << fill;
    }
}

TEST(TextureCodec, OtherBytesGoToStbImage) {
    std::vector<uint8_t> text = {'n', 'o', 't', ' ', 'a', 'n', ' ', 'i', 'm', 'a', 'g', 'e'};
    EXPECT_EQ(image::texture_codec(text, ""), image::TextureCodec::Stb);
    EXPECT_STREQ(image::codec_library(image::TextureCodec::Stb), "stb_image");
    EXPECT_FALSE(image::read_texture_header(text, ""));
    EXPECT_EQ(image::texture_codec(text, "image/webp"), image::TextureCodec::Webp);
}

} // namespace
