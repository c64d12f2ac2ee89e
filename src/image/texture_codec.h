// Texture images (glTF's PNG, JPEG and EXT_texture_webp; OBJ maps in any format stb_image reads),
// in two steps so that callers check the size against their limits before any pixel memory
// exists: the header, read by the library that is to decode the image, then the pixels as RGBA8,
// decoded into memory the caller provides. JPEG goes through libjpeg-turbo and PNG through
// libspng, both measured faster than stb_image on the corpus (BENCHMARKS.md, Decode and load).
#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace image {

enum class TextureCodec { Jpeg, Png, Webp, Stb };

struct TextureHeader {
    uint32_t width = 0;
    uint32_t height = 0;
    TextureCodec codec = TextureCodec::Stb;
};

// The codec the bytes (or, for WebP without its magic, the declared mime type) call for.
TextureCodec texture_codec(std::span<const uint8_t> bytes, const std::string& mime_type);

// The library behind a codec, for messages: "libjpeg-turbo", "libspng", "libwebp", "stb_image".
const char* codec_library(TextureCodec codec);

// The size from the image's header; nullopt when the codec's library finds no header it can read
// (or a PNG chunk claims more bytes than exist).
std::optional<TextureHeader> read_texture_header(std::span<const uint8_t> bytes, const std::string& mime_type);

// Decodes the image whose header read_texture_header gave as `header` into `rgba` (exactly
// width * height * 4 bytes, rows top to bottom). False when the data does not decode completely to
// that size: truncated or corrupt data, a libjpeg-turbo warning, an unsupported variant.
bool decode_texture(std::span<const uint8_t> bytes, const TextureHeader& header, std::span<uint8_t> rgba);

} // namespace image
