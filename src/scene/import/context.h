// State shared by a loader's stages: the file name every message starts with, and the warnings
// collected so far. Messages read "FILE: WHERE: problem", WHERE a JSON path or an OBJ line
// (docs/command-line.md, Exit codes).
#pragma once
#include <string>
#include <vector>

#include "base/input_error.h"

namespace scene::import {

struct Context {
    std::string file_name; // file name only: messages must not leak the user's directory layout
    std::vector<std::string> warnings;

    [[noreturn]] void fail(const std::string& where, const std::string& problem) const {
        throw base::InputError(file_name + ": " + (where.empty() ? "" : where + ": ") + problem);
    }
    void warn(const std::string& where, const std::string& problem) {
        warnings.push_back(file_name + ": " + where + ": " + problem);
    }
};

// "meshes[3]" style JSON paths (an OBJ model's images are named so too).
inline std::string item(const std::string& array, size_t index) {
    return array + "[" + std::to_string(index) + "]";
}

} // namespace scene::import
