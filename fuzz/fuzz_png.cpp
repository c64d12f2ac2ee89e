// libFuzzer target: the PNG reader behind `vkphong diff`.
#include <cstddef>
#include <cstdint>

#include "base/input_error.h"
#include "fuzz_input_file.h"
#include "image/image_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::filesystem::path file = fuzz::write_input_file("input.png", data, size);
    try {
        image::read_png(file);
    } catch (const base::InputError&) {
        // Bad input is reported this way (exit 2); any other exception is a finding.
    }
    return 0;
}
