// Mip chains built on the CPU while images are decoded (in parallel), so that the upload is a
// plain copy: on lavapipe a GPU blit chain costs more than the decode itself.
#pragma once
#include <cstdint>
#include <span>

#include "base/pixel_bytes.h"

namespace scene {

// Width or height of mip level `level` of a `size`-texel side (never below 1).
inline uint32_t mip_size(uint32_t size, uint32_t level) {
    return size >> level ? size >> level : 1;
}

// The bytes of levels 1..N of a width x height RGBA8 image: what build_mip_chain returns.
uint64_t mip_chain_bytes(uint32_t width, uint32_t height);

// Levels 1..N (down to 1x1) of an RGBA8 image, tightly packed one after another. Each texel is the
// area average of the level-above texels it covers (2x2 for even sides, up to 3x3 for odd ones);
// with `srgb` the colour channels
// are averaged in linear light, as a sampler's sRGB decode expects. Alpha is always linear.
base::PixelBytes build_mip_chain(std::span<const uint8_t> rgba, uint32_t width, uint32_t height, bool srgb);

} // namespace scene
