// Image pixels, for every model format: each image is decoded once (image/texture_codec.h:
// libjpeg-turbo, libspng, libwebp; RGBA8), all of them in parallel, with its mip chains. An image
// that cannot be had or decoded becomes a 1x1 neutral with a warning.
#pragma once
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "scene/import/context.h"
#include "scene/import/load_options.h"
#include "scene/import/model_folder.h"
#include "scene/model.h"

namespace scene::import {

// An image file's bytes, as fetched: a file's (shared by every image that names it), or a view
// into a buffer the caller keeps alive.
struct EncodedImage {
    std::shared_ptr<const std::vector<uint8_t>> file;
    std::span<const uint8_t> bytes; // into *file or into a buffer the loader holds (a glTF bufferView)
    std::string mime_type;          // as the file declares it; empty: known from the bytes alone
};

// Reads the image files of one model: each file once however many images name it, its bytes
// counted against the model's byte limit as it is read, so that references to one large file
// cost its size once and many large files fail before they are all in memory.
class ImageFiles {
public:
    // bytes_used: what the model holds already (its buffers); the files read are added to it.
    ImageFiles(const ModelFolder& folder, const LoadLimits& limits, uint64_t& bytes_used)
        : folder_(folder), limits_(limits), bytes_used_(bytes_used) {}
    // The file's bytes, nullopt when it cannot be read (the caller warns). Fails through `ctx`
    // at `where` when the file is over the limit, or when it brings the model over it.
    std::optional<EncodedImage> read(const Context& ctx, const std::string& where, const std::filesystem::path& file);

private:
    const ModelFolder& folder_;
    const LoadLimits& limits_;
    uint64_t& bytes_used_;
    std::map<std::filesystem::path, std::shared_ptr<const std::vector<uint8_t>>> read_;
};

// encoded[i] holds out.images[i]'s bytes, or nullopt when they could not be had (the fetcher
// warned). bytes_used counts what the model holds already (buffers, the image files). Checks each
// header against the limits (throws), counting the pixels each used image keeps with its mips,
// decodes the used images in parallel with their mip chains, and gives every image that has no
// bytes or fails to decode the neutral 1x1 fallback (flat normal for normal maps).
void decode_fetched_images(Context& ctx, std::vector<std::optional<EncodedImage>>& encoded,
                           const LoadOptions& options, uint64_t bytes_used, Model& out);

} // namespace scene::import
