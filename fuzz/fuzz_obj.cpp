// libFuzzer target: the OBJ loader with an MTL file beside it. The input is the OBJ text, then
// a line "#---mtl---", then the MTL text: seeds say `mtllib input.mtl`, so mutations reach the
// MTL scan, tinyobjloader's LoadMtl and the material mapping as well as the OBJ side.
#include <string_view>

#include "base/input_error.h"
#include "fuzz_gltf_common.h"
#include "fuzz_input_file.h"
#include "scene/import/obj/loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const scene::LoadOptions options = fuzz::fuzz_options();
    constexpr std::string_view SEPARATOR = "\n#---mtl---\n";
    std::string_view input(reinterpret_cast<const char*>(data), size);
    size_t split = input.find(SEPARATOR);
    std::string_view obj = input.substr(0, split);
    std::string_view mtl = split == std::string_view::npos ? std::string_view() : input.substr(split + SEPARATOR.size());
    fuzz::write_input_file("input.mtl", reinterpret_cast<const uint8_t*>(mtl.data()), mtl.size());
    std::filesystem::path file =
        fuzz::write_input_file("input.obj", reinterpret_cast<const uint8_t*>(obj.data()), obj.size());
    try {
        scene::load_obj(file, options);
    } catch (const base::InputError&) {
        // The contract's answer to bad input (exit 2); anything else escaping is a finding.
    }
    return 0;
}
