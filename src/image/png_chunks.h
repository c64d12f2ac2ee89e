// stb_image grows its buffer to whatever length a PNG chunk claims before reading it (a few bytes
// can ask for 2 GiB), so PNG bytes are checked here before stb sees them.
#pragma once
#include <array>
#include <cstdint>
#include <span>

namespace image {

inline constexpr std::array<uint8_t, 8> PNG_SIGNATURE = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

// True when `bytes` start with the PNG signature.
bool is_png(std::span<const uint8_t> bytes);

// For PNG data: true when every chunk's claimed length fits inside the bytes that exist (chunks
// after IEND are ignored, as decoders do). Data that is not a PNG passes unchanged.
bool png_chunks_fit(std::span<const uint8_t> bytes);

} // namespace image
