// Helpers shared by the fuzz targets: the readers under test take a path, not bytes, so every
// input goes through a real file in a temporary folder of this process.
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>

namespace fuzz {

// This process's own temporary folder (made on first use, removed at exit).
const std::filesystem::path& temp_folder();

// Writes the input to `name` inside this process's own temporary folder and returns its path.
// The folder is per process so that parallel libFuzzer jobs never read each other's inputs, and
// it holds nothing else, so a model's relative URIs can only reach the input itself.
std::filesystem::path write_input_file(const char* name, const uint8_t* data, size_t size);

} // namespace fuzz
