// Image pixels: each glTF image is fetched and decoded once (stb_image, RGBA8), all of them in
// parallel. An image that cannot be read or decoded becomes a 1x1 neutral with a warning.
#pragma once
#include <cstdint>
#include <filesystem>

#include <tiny_gltf.h>

#include "scene/gltf_context.h"
#include "scene/gltf_loader.h"
#include "scene/model.h"

namespace scene::gltf {

// Fills out.images[i].rgba/width/height (records made by build_materials). bytes_used counts
// buffer bytes already held, toward options.limits.max_total_bytes.
void decode_images(Context& ctx, const tinygltf::Model& model, const std::filesystem::path& model_dir,
                   const LoadOptions& options, uint64_t bytes_used, Model& out);

} // namespace scene::gltf
