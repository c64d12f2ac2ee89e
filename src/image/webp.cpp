#include "image/webp.h"

#include <cstring>

#include <webp/decode.h>

namespace image {

bool is_webp(std::span<const uint8_t> bytes) {
    return bytes.size() >= 12 && std::memcmp(bytes.data(), "RIFF", 4) == 0 &&
           std::memcmp(bytes.data() + 8, "WEBP", 4) == 0;
}

std::optional<WebpSize> webp_size(std::span<const uint8_t> bytes) {
    int width = 0;
    int height = 0;
    if (!WebPGetInfo(bytes.data(), bytes.size(), &width, &height) || width <= 0 || height <= 0) {
        return std::nullopt;
    }
    return WebpSize{uint32_t(width), uint32_t(height)};
}

bool decode_webp(std::span<const uint8_t> bytes, WebpSize size, std::span<uint8_t> rgba) {
    // libwebp checks the bitstream's size against the output buffer's before writing.
    size_t stride = size_t(size.width) * 4;
    return rgba.size() == stride * size.height &&
           WebPDecodeRGBAInto(bytes.data(), bytes.size(), rgba.data(), rgba.size(), int(stride)) != nullptr;
}

} // namespace image
