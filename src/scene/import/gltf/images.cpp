#include "scene/import/gltf/images.h"

#include <algorithm>
#include <optional>
#include <span>

#include "scene/import/gltf/files.h"
#include "scene/import/image_decode.h"

namespace scene::gltf {

namespace {

// The image's encoded bytes, or nullopt (with a warning) when they cannot be had.
std::optional<import::EncodedImage> fetch(Context& ctx, const tinygltf::Model& model, size_t index,
                                          const import::ModelFolder& folder, import::ImageFiles& files) {
    const tinygltf::Image& image = model.images[index];
    std::string path = item("images", index);
    import::EncodedImage out;
    out.mime_type = image.mimeType;
    if (image.bufferView >= 0) {
        const tinygltf::BufferView& view = model.bufferViews[size_t(image.bufferView)];
        const std::vector<unsigned char>& data = model.buffers[size_t(view.buffer)].data;
        if (uint64_t(view.byteOffset) + view.byteLength > data.size()) {
            ctx.fail(path + ".bufferView",
                     "bufferView " + std::to_string(image.bufferView) + " runs past the end of its buffer");
        }
        out.bytes = std::span<const uint8_t>(data.data() + view.byteOffset, view.byteLength);
        return out;
    }
    if (is_data_uri(image.uri)) {
        std::optional<std::vector<uint8_t>> bytes = decode_data_uri(image.uri);
        if (!bytes) {
            ctx.warn(path + ".uri", "data: URI is not valid base64; using a neutral 1x1 image");
            return std::nullopt;
        }
        out.file = std::make_shared<const std::vector<uint8_t>>(std::move(*bytes));
        out.bytes = *out.file;
        return out;
    }
    // The JSON pre-pass already refused bad encodings and URIs outside the folder; the folder
    // checks the file it opens once more.
    std::string decoded = percent_decode(image.uri).value_or(image.uri);
    std::optional<import::EncodedImage> read;
    if (std::optional<std::filesystem::path> file = folder.resolve(decoded)) {
        read = files.read(ctx, path + ".uri", *file);
    }
    if (!read) {
        ctx.warn(path + ".uri", "cannot read '" + decoded + "'; using a neutral 1x1 image");
        return std::nullopt;
    }
    read->mime_type = out.mime_type;
    return read;
}

const tinygltf::Value* texture_extension(const tinygltf::Texture& texture, const char* name) {
    auto it = texture.extensions.find(name);
    return it == texture.extensions.end() ? nullptr : &it->second;
}

// The extension's `source` image index, or -1 (check_document checked it is one of the images).
int extension_source(const tinygltf::Value* extension) {
    if (extension == nullptr || !extension->Has("source") || !extension->Get("source").IsNumber()) {
        return -1;
    }
    return int(extension->Get("source").GetNumberAsInt());
}

} // namespace

uint32_t texture_image(const Context& ctx, const tinygltf::Model& model, size_t texture) {
    const tinygltf::Texture& src = model.textures[texture];
    std::string path = item("textures", texture);
    if (int webp = extension_source(texture_extension(src, "EXT_texture_webp")); webp >= 0) {
        return uint32_t(webp);
    }
    if (src.source >= 0) {
        return uint32_t(src.source);
    }
    const tinygltf::Value* basisu = texture_extension(src, "KHR_texture_basisu");
    if (basisu != nullptr) {
        const std::vector<std::string>& required = model.extensionsRequired;
        if (std::find(required.begin(), required.end(), "KHR_texture_basisu") != required.end()) {
            ctx.fail(path, "KHR_texture_basisu is required, but its KTX2 images cannot be decoded here "
                           "and the texture has no fallback source");
        }
        if (int ktx2 = extension_source(basisu); ktx2 >= 0) {
            return uint32_t(ktx2);
        }
    }
    ctx.fail(path, "no source image");
}

void decode_images(Context& ctx, const tinygltf::Model& model, const import::ModelFolder& folder,
                   const LoadOptions& options, uint64_t bytes_used, Model& out) {
    std::vector<std::optional<import::EncodedImage>> encoded(out.images.size());
    import::ImageFiles files(folder, options.limits, bytes_used);
    for (size_t i = 0; i < out.images.size(); ++i) {
        encoded[i] = fetch(ctx, model, i, folder, files);
    }
    import::decode_fetched_images(ctx, encoded, options, bytes_used, out);
}

} // namespace scene::gltf
