// Image pixels, for every model format: each image is decoded once (image/texture_codec.h:
// libjpeg-turbo, libspng, libwebp; RGBA8), all of them in parallel, with its mip chains. An image
// that cannot be had or decoded becomes a 1x1 neutral with a warning.
#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "scene/import/context.h"
#include "scene/import/load_options.h"
#include "scene/model.h"

namespace scene::import {

// An image file's bytes, as fetched: owned, or a view into a buffer the caller keeps alive.
struct EncodedImage {
    std::vector<uint8_t> owned;
    std::span<const uint8_t> bytes; // into owned or into a buffer the loader holds (a glTF bufferView)
    std::string mime_type;          // as the file declares it; empty: known from the bytes alone
};

// encoded[i] holds out.images[i]'s bytes, or nullopt when they could not be had (the fetcher
// warned). Checks each header against the limits (throws),
// decodes the used images in parallel with their mip chains, and gives every image that has no
// bytes or fails to decode the neutral 1x1 fallback (flat normal for normal maps).
void decode_fetched_images(Context& ctx, std::vector<std::optional<EncodedImage>>& encoded,
                           const LoadOptions& options, uint64_t bytes_used, Model& out);

} // namespace scene::import
