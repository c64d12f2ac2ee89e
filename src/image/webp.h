// WebP images (glTF's EXT_texture_webp) through libwebp: the header's size first, so that callers
// check it against their limits before any pixel memory exists, then a decode into RGBA8.
#pragma once
#include <cstdint>
#include <optional>
#include <span>

namespace image {

// True when `bytes` start like a WebP file ("RIFF", a length, "WEBP").
bool is_webp(std::span<const uint8_t> bytes);

struct WebpSize {
    uint32_t width = 0;
    uint32_t height = 0;
};

// The size the WebP header gives, or nullopt when libwebp cannot read a header from `bytes`.
std::optional<WebpSize> webp_size(std::span<const uint8_t> bytes);

// Decodes into `rgba` (size.width * size.height * 4 bytes, rows top to bottom) for an image whose
// header gave `size`; false when the data does not decode (truncated, corrupt, animated).
bool decode_webp(std::span<const uint8_t> bytes, WebpSize size, std::span<uint8_t> rgba);

} // namespace image
