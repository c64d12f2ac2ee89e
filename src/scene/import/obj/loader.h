// Loads a Wavefront OBJ file with its MTL materials into a scene::Model (tinyobjloader parses,
// after scan.cpp has checked every line it will read).
#pragma once
#include <filesystem>

#include "scene/import/load_options.h"
#include "scene/model.h"

namespace scene {

// Throws InputError with one line "FILE: line N: problem" for invalid OBJ or MTL input.
// Recoverable problems (a missing .mtl or map) become Model::warnings with fallbacks.
Model load_obj(const std::filesystem::path& file, const LoadOptions& options, LoadTimings* timings = nullptr);

} // namespace scene
