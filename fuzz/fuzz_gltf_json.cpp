// libFuzzer target: the glTF loader fed .gltf JSON; seeds carry their buffers and images as
// data: URIs, since the input is a single file with no siblings.
#include "fuzz_gltf_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    fuzz::load_gltf_bytes("input.gltf", data, size);
    return 0;
}
