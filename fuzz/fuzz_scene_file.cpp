// libFuzzer target: the scene file parser (JSON version 1, docs/scene-file.md).
#include <cstddef>
#include <cstdint>
#include <string>

#include "base/input_error.h"
#include "scene/config/scene_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string text(reinterpret_cast<const char*>(data), size);
    try {
        scene::parse_scene_json(text, "fuzz.json");
    } catch (const base::InputError&) {
        // Bad input is reported this way (exit 2); any other exception is a finding.
    }
    return 0;
}
