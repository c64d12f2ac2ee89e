// PNG files: writing rendered frames and reading images to compare.
#pragma once
#include <cstdint>
#include <filesystem>
#include <vector>

namespace image {

struct Rgba8Image {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> pixels; // width * height * 4, rows top to bottom
};

// Writes atomically (temporary file then rename), so a failed run never leaves a partial PNG.
// Throws scene::InputError when the file cannot be written.
void write_png(const std::filesystem::path& path, const Rgba8Image& image);

// Throws scene::InputError "PATH: not a PNG file" / "PATH: cannot read" on bad input.
Rgba8Image read_png(const std::filesystem::path& path);

} // namespace image
