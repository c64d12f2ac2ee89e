// libFuzzer target: a sequence's output pattern (app/frame_output.h), as --output and a job's
// `output` give it: the first four bytes are the frame count, the rest the pattern. A pattern that
// is accepted must give every frame a file of its own: the first, second and last frame are
// expanded and compared.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "app/frame_output.h"
#include "base/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size < 4)
        return 0;
    uint32_t frames = 0;
    std::memcpy(&frames, data, 4);
    frames = frames % 1000000 + 1; // the frame limit
    std::string pattern(reinterpret_cast<const char*>(data + 4), size - 4);
    if (pattern == "-")
        return 0; // the raw stream checks standard output, which is the fuzzer's
    try {
        app::FrameOutput output(pattern, frames, "--output");
        const uint32_t checked[] = {0, 1, frames - 1};
        for (uint32_t a : checked)
            for (uint32_t b : checked)
                if (a < b && b < frames && output.path(a) == output.path(b))
                    __builtin_trap(); // two frames written to one file
    } catch (const base::InputError&) {
        // Bad input is reported this way (exit 2); any other exception is a finding.
    }
    return 0;
}
