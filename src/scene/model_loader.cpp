#include "scene/model_loader.h"

#include <algorithm>
#include <cctype>
#include <string>

#include "scene/obj_loader.h"

namespace scene {

Model load_model(const std::filesystem::path& file, const LoadOptions& options, LoadTimings* timings) {
    std::string extension = file.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return extension == ".obj" ? load_obj(file, options, timings) : load_gltf(file, options, timings);
}

} // namespace scene
