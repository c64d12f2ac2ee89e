// Reading a model's files: with a size cap, and, for the files a model names (glTF buffers and
// images, MTL files and their maps), only inside the model's folder.
#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scene/import/context.h"

namespace scene::import {

// The model file the user named, as every loader starts from it: a Context named after it, and
// its bytes. Throws "FILE: cannot open the file" when it cannot be opened or is not a regular
// file, and when it holds more than max_bytes. The files a model names are read through ModelFolder.
struct ModelFile {
    Context ctx;
    std::vector<uint8_t> bytes;
};
ModelFile open_model_file(const std::filesystem::path& path, uint64_t max_bytes);

// The folder a model's own files (buffers, images, MTL files and their maps) must lie in, unless
// allow_external. Every such file is found with resolve and read with read or read_prefix, which
// check containment again on the open descriptor that is then read, so a link swapped in between
// changes nothing.
class ModelFolder {
public:
    ModelFolder(std::filesystem::path dir, bool allow_external);
    // The folder a model file lies in ("." for a bare file name).
    static ModelFolder of(const std::filesystem::path& model_file, bool allow_external);

    // Where a relative (already decoded) URI points. nullopt when it is absolute, climbs out of
    // the folder (".."), or resolves out of it through a symbolic link (both paths with their
    // links resolved, so a model folder reached through a link works), unless allow_external.
    std::optional<std::filesystem::path> resolve(const std::string& decoded) const;

    // The whole file at a path resolve gave; nullopt when it cannot be opened or is not a regular
    // file. Throws when it holds more than max_bytes, and "'NAME' points outside the model's
    // folder (...)" when the opened file lies outside the folder.
    std::optional<std::vector<uint8_t>> read(const Context& ctx, const std::string& where,
                                             const std::filesystem::path& path, uint64_t max_bytes) const;

    // The first `length` bytes of a path resolve gave, into `out`. Never throws (tinygltf calls it):
    // false, with `err` saying why, when the file cannot be opened or read, is shorter, or lies outside.
    bool read_prefix(const std::filesystem::path& path, uint64_t length, std::vector<unsigned char>& out,
                     std::string& err) const;

private:
    std::filesystem::path dir_;
    std::filesystem::path contained_in_; // what the open file is checked against; empty: anywhere
    bool allow_external_;
};

// "'NAME' points outside the model's folder (allow with --allow-external-uris)".
std::string outside_folder_message(const std::string& name);

} // namespace scene::import
