#include "scene/import/model_loader.h"

#include <algorithm>
#include <cctype>
#include <iostream>
#include <string>

#include "scene/import/gltf/loader.h"
#include "scene/import/obj/loader.h"

namespace scene {

Model load_model(const std::filesystem::path& file, const LoadOptions& options, LoadTimings* timings) {
    std::string extension = file.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    Model model = extension == ".obj" ? load_obj(file, options, timings) : load_gltf(file, options, timings);
    for (const std::string& warning : model.warnings) {
        std::cerr << "warning: " << warning << "\n";
    }
    return model;
}

} // namespace scene
