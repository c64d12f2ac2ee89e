// libFuzzer target: the glTF loader fed .glb bytes.
#include "fuzz_gltf_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    fuzz::load_gltf_bytes("input.glb", data, size);
    return 0;
}
