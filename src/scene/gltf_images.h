// Image pixels: each glTF image is fetched and decoded once (stb_image for PNG and JPEG, libwebp
// for WebP; RGBA8), all of them in parallel. An image that cannot be read or decoded becomes a
// 1x1 neutral with a warning.
#pragma once
#include <cstdint>
#include <filesystem>

#include <tiny_gltf.h>

#include "scene/gltf_context.h"
#include "scene/gltf_loader.h"
#include "scene/model.h"

namespace scene::gltf {

// The image a texture shows: EXT_texture_webp's source before the plain `source` (its PNG/JPEG
// fallback); for KHR_texture_basisu, which nothing here decodes, the plain `source`, else the
// KTX2 image itself (decode_images warns and uses the neutral), or an error when the extension
// is required. Throws InputError for a texture with no image at all.
uint32_t texture_image(const Context& ctx, const tinygltf::Model& model, size_t texture);

// Fills out.images[i].rgba/width/height (records made by build_materials). bytes_used counts
// buffer bytes already held, toward options.limits.max_total_bytes.
void decode_images(Context& ctx, const tinygltf::Model& model, const std::filesystem::path& model_dir,
                   const LoadOptions& options, uint64_t bytes_used, Model& out);

} // namespace scene::gltf
