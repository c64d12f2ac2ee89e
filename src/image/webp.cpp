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

std::optional<std::vector<uint8_t>> decode_webp(std::span<const uint8_t> bytes, WebpSize size) {
    // libwebp checks the bitstream's size against the output buffer's before writing.
    size_t stride = size_t(size.width) * 4;
    std::vector<uint8_t> rgba(stride * size.height);
    if (WebPDecodeRGBAInto(bytes.data(), bytes.size(), rgba.data(), rgba.size(), int(stride)) == nullptr) {
        return std::nullopt;
    }
    return rgba;
}

} // namespace image
