#include "image/texture_codec.h"

#include <algorithm>
#include <climits>
#include <cstring>
#include <memory>

#include <spng.h>
#include <stb_image.h>
#include <turbojpeg.h>

#include "image/png_chunks.h"
#include "image/webp.h"

namespace image {
namespace {

// JPEG is libjpeg-turbo's to judge whenever a JPEG decoder could take the bytes for one. Every
// JPEG marker starts with 0xFF, and decoders that skip 0xFF fill bytes before a marker (stb_image
// does) find an SOI after any run of them; libjpeg-turbo wants SOI at byte 0 and refuses the rest.
// So no JPEG, well-formed or not, reaches stb_image, whose JPEG decoder is not hardened against
// hostile data; none of the formats left to it (TGA, BMP, GIF, ...) starts with 0xFF 0xFF or 0xFF 0xD8.
bool is_jpeg(std::span<const uint8_t> bytes) {
    return bytes.size() >= 2 && bytes[0] == 0xFF && (bytes[1] == 0xD8 || bytes[1] == 0xFF);
}

struct JpegDecoder {
    std::unique_ptr<void, int (*)(tjhandle)> handle{tjInitDecompress(), tjDestroy};
};

struct PngDecoder {
    std::unique_ptr<spng_ctx, void (*)(spng_ctx*)> ctx{spng_ctx_new(0), spng_ctx_free};

    // False when libspng cannot start on the bytes. Chunks may claim no more than the file holds,
    // and the ancillary chunks libspng keeps (text, ICC profiles, decompressed or not) at most a
    // few MiB: a small file cannot make it allocate much.
    bool open(std::span<const uint8_t> bytes) {
        constexpr size_t ANCILLARY_CACHE = 4u << 20;
        return ctx && spng_set_png_buffer(ctx.get(), bytes.data(), bytes.size()) == 0 &&
               spng_set_chunk_limits(ctx.get(), bytes.size(), ANCILLARY_CACHE) == 0;
    }
};

std::optional<TextureHeader> jpeg_header(std::span<const uint8_t> bytes) {
    JpegDecoder jpeg;
    int width = 0, height = 0, subsampling = 0, colorspace = 0;
    if (!jpeg.handle || bytes.size() > ULONG_MAX ||
        tjDecompressHeader3(jpeg.handle.get(), bytes.data(), static_cast<unsigned long>(bytes.size()), &width,
                            &height, &subsampling, &colorspace) != 0 ||
        width <= 0 || height <= 0)
        return std::nullopt;
    return TextureHeader{uint32_t(width), uint32_t(height), TextureCodec::Jpeg};
}

bool decode_jpeg(std::span<const uint8_t> bytes, const TextureHeader& header, std::span<uint8_t> rgba) {
    JpegDecoder jpeg;
    // A warning (truncated data, a corrupt segment) is a failure, as it would otherwise leave grey
    // blocks in the texture; progressive files are held to libjpeg-turbo's scan limit, so that a
    // small file cannot take minutes.
    const int flags = TJFLAG_STOPONWARNING | TJFLAG_LIMITSCANS;
    return jpeg.handle &&
           tjDecompress2(jpeg.handle.get(), bytes.data(), static_cast<unsigned long>(bytes.size()), rgba.data(),
                         int(header.width), int(header.width * 4), int(header.height), TJPF_RGBA, flags) == 0;
}

std::optional<TextureHeader> png_header(std::span<const uint8_t> bytes) {
    PngDecoder png;
    spng_ihdr ihdr{};
    if (!png_chunks_fit(bytes) || !png.open(bytes) || spng_get_ihdr(png.ctx.get(), &ihdr) != 0 ||
        ihdr.width == 0 || ihdr.height == 0)
        return std::nullopt;
    return TextureHeader{ihdr.width, ihdr.height, TextureCodec::Png};
}

bool decode_png(std::span<const uint8_t> bytes, std::span<uint8_t> rgba) {
    PngDecoder png;
    size_t size = 0;
    // Transparency chunks applied (as stb_image did), no gamma: the bytes are the texture's values.
    return png.open(bytes) && spng_decoded_image_size(png.ctx.get(), SPNG_FMT_RGBA8, &size) == 0 &&
           size == rgba.size() &&
           spng_decode_image(png.ctx.get(), rgba.data(), rgba.size(), SPNG_FMT_RGBA8, SPNG_DECODE_TRNS) == 0;
}

std::optional<TextureHeader> stb_header(std::span<const uint8_t> bytes) {
    int width = 0, height = 0, channels = 0;
    if (bytes.size() > size_t(INT_MAX) ||
        !stbi_info_from_memory(bytes.data(), int(bytes.size()), &width, &height, &channels) || width <= 0 ||
        height <= 0)
        return std::nullopt;
    return TextureHeader{uint32_t(width), uint32_t(height), TextureCodec::Stb};
}

bool decode_stb(std::span<const uint8_t> bytes, const TextureHeader& header, std::span<uint8_t> rgba) {
    int width = 0, height = 0, channels = 0;
    std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
        stbi_load_from_memory(bytes.data(), int(bytes.size()), &width, &height, &channels, 4), stbi_image_free);
    if (!pixels || uint32_t(width) != header.width || uint32_t(height) != header.height)
        return false;
    std::memcpy(rgba.data(), pixels.get(), rgba.size());
    return true;
}

} // namespace

TextureCodec texture_codec(std::span<const uint8_t> bytes, const std::string& mime_type) {
    if (is_webp(bytes) || mime_type == "image/webp")
        return TextureCodec::Webp;
    if (is_jpeg(bytes))
        return TextureCodec::Jpeg;
    if (is_png(bytes))
        return TextureCodec::Png;
    return TextureCodec::Stb; // OBJ maps: TGA, BMP, ...
}

const char* codec_library(TextureCodec codec) {
    switch (codec) {
    case TextureCodec::Jpeg:
        return "libjpeg-turbo";
    case TextureCodec::Png:
        return "libspng";
    case TextureCodec::Webp:
        return "libwebp";
    default:
        return "stb_image";
    }
}

std::optional<TextureHeader> read_texture_header(std::span<const uint8_t> bytes, const std::string& mime_type) {
    switch (texture_codec(bytes, mime_type)) {
    case TextureCodec::Webp: {
        std::optional<WebpSize> size = webp_size(bytes);
        return size ? std::optional(TextureHeader{size->width, size->height, TextureCodec::Webp}) : std::nullopt;
    }
    case TextureCodec::Jpeg:
        return jpeg_header(bytes);
    case TextureCodec::Png:
        return png_header(bytes);
    default:
        return stb_header(bytes);
    }
}

bool decode_texture(std::span<const uint8_t> bytes, const TextureHeader& header, std::span<uint8_t> rgba) {
    if (header.width == 0 || header.height == 0 ||
        rgba.size() != size_t(header.width) * size_t(header.height) * 4)
        return false;
    switch (header.codec) {
    case TextureCodec::Webp:
        return decode_webp(bytes, WebpSize{header.width, header.height}, rgba);
    case TextureCodec::Jpeg:
        return decode_jpeg(bytes, header, rgba);
    case TextureCodec::Png:
        return decode_png(bytes, rgba);
    default:
        return decode_stb(bytes, header, rgba);
    }
}

} // namespace image
