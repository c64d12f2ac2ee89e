// Image pixels: each glTF image is fetched and decoded once (image/texture_codec.h: libjpeg-turbo,
// libspng, libwebp; RGBA8), all of them in parallel. An image that cannot be read or decoded becomes a
// 1x1 neutral with a warning.
#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "scene/gltf_context.h"
#include "scene/gltf_files.h"
#include "scene/gltf_loader.h"
#include "scene/model.h"

namespace scene::gltf {

// The image a texture shows: EXT_texture_webp's source before the plain `source` (its PNG/JPEG
// fallback); for KHR_texture_basisu, which nothing here decodes, the plain `source`, else the
// KTX2 image itself (decode_images warns and uses the neutral), or an error when the extension
// is required. Throws InputError for a texture with no image at all.
uint32_t texture_image(const Context& ctx, const tinygltf::Model& model, size_t texture);

// An image file's bytes, as fetched: owned, or a view into a buffer the caller keeps alive.
struct EncodedImage {
    std::vector<uint8_t> owned;
    std::span<const uint8_t> bytes; // into owned or into a tinygltf buffer
    std::string mime_type;          // as the file declares it; empty: known from the bytes alone
};

// Fills out.images[i].rgba/width/height (records made by build_materials). bytes_used counts
// buffer bytes already held, toward options.limits.max_total_bytes.
void decode_images(Context& ctx, const tinygltf::Model& model, const ModelFolder& folder,
                   const LoadOptions& options, uint64_t bytes_used, Model& out);

// The part shared with the OBJ loader: encoded[i] holds out.images[i]'s bytes, or nullopt when
// they could not be had (the fetcher warned). Checks each header against the limits (throws),
// decodes the used images in parallel with their mip chains, and gives every image that has no
// bytes or fails to decode the neutral 1x1 fallback (flat normal for normal maps).
void decode_fetched_images(Context& ctx, std::vector<std::optional<EncodedImage>>& encoded,
                           const LoadOptions& options, uint64_t bytes_used, Model& out);

} // namespace scene::gltf
