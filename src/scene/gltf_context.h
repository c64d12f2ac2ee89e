// State shared by the loader's stages: the file name every message starts with, and the
// warnings collected so far. Messages read "FILE: JSON.path: problem" (DESIGN.md, exit codes).
#pragma once
#include <string>
#include <vector>

#include "base/input_error.h"

namespace scene::gltf {

struct Context {
    std::string file_name; // file name only: messages must not leak the user's directory layout
    std::vector<std::string> warnings;

    [[noreturn]] void fail(const std::string& json_path, const std::string& problem) const {
        throw base::InputError(file_name + ": " + (json_path.empty() ? "" : json_path + ": ") + problem);
    }
    void warn(const std::string& json_path, const std::string& problem) {
        warnings.push_back(file_name + ": " + json_path + ": " + problem);
    }
};

// "meshes[3]" style JSON paths.
inline std::string item(const std::string& array, size_t index) {
    return array + "[" + std::to_string(index) + "]";
}

} // namespace scene::gltf
