// glTF image sources: which image a texture shows, and each image's bytes (a bufferView, a data:
// URI or a file), decoded by scene/import/image_decode.h.
#pragma once
#include <cstdint>

#include <tiny_gltf.h>

#include "scene/import/gltf/context.h"
#include "scene/import/load_options.h"
#include "scene/model.h"
#include "scene/import/model_folder.h"

namespace scene::gltf {

// The image a texture shows: EXT_texture_webp's source before the plain `source` (its PNG/JPEG
// fallback); for KHR_texture_basisu, which nothing here decodes, the plain `source`, else the
// KTX2 image itself (decode_images warns and uses the neutral), or an error when the extension
// is required. Throws InputError for a texture with no image at all.
uint32_t texture_image(const Context& ctx, const tinygltf::Model& model, size_t texture);

// Fills out.images[i].rgba/width/height (records made by build_materials). bytes_used counts
// buffer bytes already held, toward options.limits.max_total_bytes.
void decode_images(Context& ctx, const tinygltf::Model& model, const import::ModelFolder& folder,
                   const LoadOptions& options, uint64_t bytes_used, Model& out);

} // namespace scene::gltf
