// libFuzzer target: `vkphong diff EXPECTED_DIR ACTUAL_DIR` (app/dir_diff.h) over two folders the
// input builds. Each three bytes add one entry: byte 0 picks the side (bit 0) and the kind
// (bits 1-3: a PNG, another PNG, a PNG of another size, bytes that are no PNG, a folder, a link to
// ".", to "..", to another entry's name), byte 1 its name from a pool of odd ones, byte 2 the
// folder it goes in (one made before on that side, or the top).
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include "app/dir_diff.h"
#include "base/input_error.h"
#include "fuzz_input_file.h"
#include "image/image_file.h"

namespace fs = std::filesystem;

namespace {

const std::array<const char*, 8> NAMES = {"a.png", "b.png", "sub", "new\nline.png",
                                          "\xff\xfe.png", ".hidden.png", "c.PNG", "d.png.png"};

// Three small PNGs, written once: two of one size that differ, one of another size.
struct Images {
    std::vector<char> first, second, other_size;
};

std::vector<char> png_bytes(const fs::path& path, uint32_t width, uint8_t value) {
    image::Rgba8Image image{width, 2, std::vector<uint8_t>(size_t(width) * 2 * 4, value)};
    image::write_png(path, image);
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const Images& images() {
    static const Images made = [] {
        fs::path scratch = fuzz::temp_folder() / "image.png";
        return Images{png_bytes(scratch, 2, 10), png_bytes(scratch, 2, 200), png_bytes(scratch, 3, 10)};
    }();
    return made;
}

void write_bytes(const fs::path& path, const std::vector<char>& bytes) {
    std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const Images& pngs = images();
    const fs::path expected = fuzz::temp_folder() / "expected";
    const fs::path actual = fuzz::temp_folder() / "actual";
    std::error_code ignored;
    fs::remove_all(expected, ignored);
    fs::remove_all(actual, ignored);
    fs::create_directory(expected);
    fs::create_directory(actual);
    std::array<std::vector<fs::path>, 2> folders = {{{expected}, {actual}}};
    for (size_t at = 0; at + 3 <= size && at < 3 * 32; at += 3) {
        std::vector<fs::path>& side = folders[data[at] & 1];
        const fs::path path = side[data[at + 2] % side.size()] / NAMES[data[at + 1] % NAMES.size()];
        if (fs::exists(fs::symlink_status(path, ignored)))
            continue;
        switch ((data[at] >> 1) & 7) {
        case 0:
            write_bytes(path, pngs.first);
            break;
        case 1:
            write_bytes(path, pngs.second);
            break;
        case 2:
            write_bytes(path, pngs.other_size);
            break;
        case 3:
            write_bytes(path, {'\x89', 'P', 'N', 'G', char(data[at + 2])});
            break;
        case 4:
            if (fs::create_directory(path, ignored))
                side.push_back(path);
            break;
        case 5:
            fs::create_directory_symlink(".", path, ignored);
            break;
        case 6:
            fs::create_directory_symlink("..", path, ignored);
            break;
        default:
            fs::create_symlink(NAMES[data[at + 2] % NAMES.size()], path, ignored);
        }
    }
    try {
        app::compare_directories(expected, {actual}, app::DiffThresholds{}, std::nullopt);
    } catch (const base::InputError&) {
        // Bad input is reported this way (exit 2); any other exception is a finding.
    }
    return 0;
}
