// The one entry point for model files: picks the loader by the file's extension.
#pragma once
#include <filesystem>

#include "scene/import/load_options.h"
#include "scene/model.h"

namespace scene {

// .obj (any case): load_obj; anything else: load_gltf (.gltf, .glb, or a GLB by its magic). Each
// loader warning is printed to stderr as "warning: ..." here, once for both loaders.
Model load_model(const std::filesystem::path& file, const LoadOptions& options, LoadTimings* timings = nullptr);

} // namespace scene
