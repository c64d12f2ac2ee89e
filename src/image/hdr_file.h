// Radiance .hdr files (RGBE): the equirectangular environment images of PBR's image-based light.
#pragma once
#include <cstdint>
#include <filesystem>
#include <vector>

namespace image {

struct HdrImage {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<float> rgba; // linear, width * height * 4 (alpha 1), rows top to bottom
    bool empty() const { return rgba.empty(); }
};

// Throws base::InputError "PATH: cannot read file", "PATH: not a Radiance HDR image (reason)" or
// "PATH: image too large (WxH; at most 16384 a side and 33554432 pixels)".
HdrImage read_hdr(const std::filesystem::path& path);

} // namespace image
