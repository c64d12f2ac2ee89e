#include "fuzz_input_file.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <system_error>

#include <unistd.h>

namespace fuzz {

namespace {

std::filesystem::path& temp_dir() {
    static std::filesystem::path dir;
    return dir;
}

// Runs at normal exit; a crash leaves the folder behind, which is where its input is wanted anyway.
void remove_temp_dir() {
    std::error_code ignored;
    std::filesystem::remove_all(temp_dir(), ignored);
}

} // namespace

const std::filesystem::path& temp_folder() {
    std::filesystem::path& dir = temp_dir();
    if (dir.empty()) {
        dir = std::filesystem::temp_directory_path() / ("vkphong-fuzz-" + std::to_string(getpid()));
        std::filesystem::create_directories(dir);
        std::atexit(&remove_temp_dir);
    }
    return dir;
}

std::filesystem::path write_input_file(const char* name, const uint8_t* data, size_t size) {
    std::filesystem::path path = temp_folder() / name;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    out.close();
    if (!out) {
        // A harness that cannot write its input would report every run as a pass.
        std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
        std::abort();
    }
    return path;
}

} // namespace fuzz
