// libFuzzer target: the Radiance .hdr reader of --environment (image/hdr_file.h, stb_image): the
// header's size checked against the limits before any pixel memory, then the RGBE scanlines.
#include <cstddef>
#include <cstdint>

#include "base/input_error.h"
#include "fuzz_input_file.h"
#include "image/hdr_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        image::read_hdr(fuzz::write_input_file("environment.hdr", data, size));
    } catch (const base::InputError&) {
        // Bad input is reported this way (exit 2); any other exception is a finding.
    }
    return 0;
}
