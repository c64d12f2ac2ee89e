// Loads a glTF 2.0 file (.gltf or .glb) into a scene::Model, validating everything first.
#pragma once
#include <filesystem>

#include "scene/import/load_options.h"
#include "scene/model.h"

namespace scene {

// Throws InputError with one line "FILE: JSON.path: problem" for any invalid or unsupported file.
// Recoverable problems (an image that fails to decode) become Model::warnings with fallbacks.
Model load_gltf(const std::filesystem::path& file, const LoadOptions& options,
                LoadTimings* timings = nullptr);

} // namespace scene
