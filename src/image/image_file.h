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

// Writes through base::OutputFile: a regular file atomically (temporary file then rename), so a
// failed run never leaves a partial PNG; a device or FIFO in place (the rules: output_file.h).
// Throws base::InputError "PATH: cannot write file (reason)", base::Stopped on SIGINT/SIGTERM
// while waiting for a FIFO; std::invalid_argument for an empty image, a side over 16384 or a
// pixel buffer that does not match the size.
void write_png(const std::filesystem::path& path, const Rgba8Image& image);

// Throws base::InputError "PATH: cannot read file", "PATH: not a PNG file",
// "PATH: corrupt PNG (reason)" or "PATH: image too large (WxH, limit 16384x16384)".
Rgba8Image read_png(const std::filesystem::path& path);

} // namespace image
