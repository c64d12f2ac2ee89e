// The glTF targets differ only in the file name the bytes are saved under, which picks the
// loader's GLB or JSON path.
#pragma once
#include <cstddef>
#include <cstdint>

namespace fuzz {

// Loads the bytes as a model saved under `name`; bad input must end in base::InputError.
void load_gltf_bytes(const char* name, const uint8_t* data, size_t size);

} // namespace fuzz
