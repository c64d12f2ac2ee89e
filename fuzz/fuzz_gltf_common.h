// The glTF targets differ only in the file name the bytes are saved under, which picks the
// loader's GLB or JSON path.
#pragma once
#include <cstddef>
#include <cstdint>

#include "scene/import/gltf/loader.h"

namespace fuzz {

// Limits low enough for libFuzzer's RSS limit under ASan; the checks are the same (all targets).
scene::LoadOptions fuzz_options();

// Loads the bytes as a model saved under `name`; bad input must end in base::InputError.
void load_gltf_bytes(const char* name, const uint8_t* data, size_t size);

} // namespace fuzz
