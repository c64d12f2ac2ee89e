// Images and scratch paths shared by the image tests.
#pragma once
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "image/image_file.h"

namespace image_test {

inline image::Rgba8Image filled_image(uint32_t width, uint32_t height, uint8_t r, uint8_t g, uint8_t b,
                                      uint8_t a = 255) {
    image::Rgba8Image image{width, height, std::vector<uint8_t>(size_t{width} * height * 4)};
    for (size_t i = 0; i < image.pixels.size(); i += 4) {
        image.pixels[i] = r;
        image.pixels[i + 1] = g;
        image.pixels[i + 2] = b;
        image.pixels[i + 3] = a;
    }
    return image;
}

// Smooth shading plus per-pixel noise: compresses like a rendered frame, and a fixed seed keeps
// every run identical.
inline image::Rgba8Image rendered_like_image(uint32_t width, uint32_t height, uint32_t seed = 1) {
    std::mt19937 random(seed);
    std::uniform_int_distribution<int> noise(-3, 3);
    image::Rgba8Image image{width, height, std::vector<uint8_t>(size_t{width} * height * 4)};
    for (uint32_t y = 0; y < height; ++y) {
        for (uint32_t x = 0; x < width; ++x) {
            uint8_t* p = &image.pixels[(size_t{y} * width + x) * 4];
            const int shade = static_cast<int>(200.0 * x / width + 40.0 * y / height);
            p[0] = static_cast<uint8_t>(std::clamp(shade + noise(random), 0, 255));
            p[1] = static_cast<uint8_t>(std::clamp(shade / 2 + noise(random), 0, 255));
            p[2] = static_cast<uint8_t>(std::clamp(255 - shade + noise(random), 0, 255));
            p[3] = 255;
        }
    }
    return image;
}

// A fresh directory per test, removed at the end, so parallel CTest runs never share files.
class ScratchDir {
public:
    ScratchDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = std::filesystem::temp_directory_path() /
                ("vkphong_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~ScratchDir() {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;

    std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

} // namespace image_test
