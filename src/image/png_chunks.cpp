#include "image/png_chunks.h"

#include <algorithm>
#include <cstring>

namespace image {
namespace {

uint32_t big_endian_u32(const uint8_t* p) {
    return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]);
}

} // namespace

bool is_png(std::span<const uint8_t> bytes) {
    return bytes.size() >= PNG_SIGNATURE.size() &&
           std::equal(PNG_SIGNATURE.begin(), PNG_SIGNATURE.end(), bytes.begin());
}

bool png_chunks_fit(std::span<const uint8_t> bytes) {
    if (!is_png(bytes))
        return true;
    // Each chunk: 4-byte length, 4-byte type, data, 4-byte CRC (PNG specification, 5.3).
    uint64_t offset = PNG_SIGNATURE.size();
    while (offset + 8 <= bytes.size()) {
        uint64_t length = big_endian_u32(&bytes[offset]);
        bool is_end = std::memcmp(&bytes[offset + 4], "IEND", 4) == 0;
        offset += 12 + length;
        if (offset > bytes.size())
            return false;
        if (is_end)
            return true;
    }
    return true; // a truncated tail is the decoder's to report
}

} // namespace image
