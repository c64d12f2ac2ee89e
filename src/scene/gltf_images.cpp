#include "scene/gltf_images.h"
#include "image/png_chunks.h"
#include "scene/mipmaps.h"

#include <atomic>
#include <climits>
#include <optional>
#include <span>
#include <thread>

#include <stb_image.h>

#include "scene/gltf_files.h"

namespace scene::gltf {

namespace {

struct Encoded {
    std::vector<uint8_t> owned;
    std::span<const uint8_t> bytes; // into owned or into a tinygltf buffer
};

// The image's encoded bytes, or nullopt (with a warning) when they cannot be had.
std::optional<Encoded> fetch(Context& ctx, const tinygltf::Model& model, size_t index,
                             const std::filesystem::path& model_dir, const LoadOptions& options) {
    const tinygltf::Image& image = model.images[index];
    std::string path = item("images", index);
    Encoded out;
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
    std::optional<std::vector<uint8_t>> bytes;
    if (is_data_uri(image.uri)) {
        bytes = decode_data_uri(image.uri);
        if (!bytes) {
            ctx.warn(path + ".uri", "data: URI is not valid base64; using a neutral 1x1 image");
        }
    } else {
        // The JSON pre-pass already refused bad encodings and URIs outside the folder; read_file
        // checks the file it opens once more.
        std::string decoded = percent_decode(image.uri).value_or(image.uri);
        std::optional<std::filesystem::path> file =
            resolve_uri(model_dir, decoded, options.allow_external_uris);
        if (file) {
            bytes = read_file(ctx, path + ".uri", *file, options.limits.max_total_bytes,
                              options.allow_external_uris ? std::filesystem::path() : model_dir);
        }
        if (!bytes) {
            ctx.warn(path + ".uri", "cannot read '" + decoded + "'; using a neutral 1x1 image");
        }
    }
    if (!bytes) {
        return std::nullopt;
    }
    out.owned = std::move(*bytes);
    out.bytes = out.owned;
    return out;
}

void fill_fallback(Image& image, bool normal_map) {
    image.width = 1;
    image.height = 1;
    image.source = "fallback";
    // A flat tangent-space normal for normal maps; white (the factor alone) for colour maps.
    image.rgba =
        normal_map ? std::vector<uint8_t>{128, 128, 255, 255} : std::vector<uint8_t>{255, 255, 255, 255};
}

void decode_one(const Encoded& encoded, Image& image, bool& ok) {
    int w = 0;
    int h = 0;
    int channels = 0;
    stbi_uc* pixels =
        stbi_load_from_memory(encoded.bytes.data(), int(encoded.bytes.size()), &w, &h, &channels, 4);
    ok = pixels != nullptr && w > 0 && h > 0 && uint32_t(w) == image.width && uint32_t(h) == image.height;
    if (ok) {
        image.rgba.assign(pixels, pixels + size_t(w) * size_t(h) * 4);
    }
    stbi_image_free(pixels);
}

} // namespace

void decode_images(Context& ctx, const tinygltf::Model& model, const std::filesystem::path& model_dir,
                   const LoadOptions& options, uint64_t bytes_used, Model& out) {
    std::vector<bool> normal_map(out.images.size(), false);
    for (const Material& m : out.materials) {
        if (m.normal.valid()) {
            normal_map[out.textures[size_t(m.normal.texture)].image] = true;
        }
    }
    std::vector<std::optional<Encoded>> encoded(out.images.size());
    for (size_t i = 0; i < out.images.size(); ++i) {
        encoded[i] = fetch(ctx, model, i, model_dir, options);
        if (!encoded[i]) {
            continue;
        }
        // Check the header's claims before any pixel memory is allocated.
        int w = 0;
        int h = 0;
        int channels = 0;
        std::span<const uint8_t> bytes = encoded[i]->bytes;
        if (bytes.size() > size_t(INT_MAX) || !image::png_chunks_fit(bytes) ||
            !stbi_info_from_memory(bytes.data(), int(bytes.size()), &w, &h, &channels) || w <= 0 || h <= 0) {
            ctx.warn(item("images", i), "'" + out.images[i].name +
                                            "' is not an image stb_image can read; "
                                            "using a neutral 1x1 image");
            encoded[i].reset();
            continue;
        }
        uint64_t pixels = uint64_t(w) * uint64_t(h);
        if (pixels > options.limits.max_image_pixels) {
            ctx.fail(item("images", i), std::to_string(w) + "x" + std::to_string(h) +
                                            " pixels exceed the limit of " +
                                            std::to_string(options.limits.max_image_pixels));
        }
        bool used = out.images[i].used_as_srgb || out.images[i].used_as_linear;
        bytes_used += used ? pixels * 4 : 0;
        if (bytes_used > options.limits.max_total_bytes) {
            ctx.fail(item("images", i), "decoded images and buffers exceed the limit of " +
                                            std::to_string(options.limits.max_total_bytes) + " bytes");
        }
        out.images[i].width = uint32_t(w);
        out.images[i].height = uint32_t(h);
    }

    std::vector<char> ok(out.images.size(), 0);
    std::atomic<size_t> next{0};
    auto worker = [&] {
        for (size_t i = next++; i < out.images.size(); i = next++) {
            // An image no material slot uses (e.g. an occlusion map) keeps the size from its
            // header but is not decoded: decode time and memory go only to what is drawn.
            if (!out.images[i].used_as_srgb && !out.images[i].used_as_linear) {
                ok[i] = 1;
            } else if (encoded[i]) {
                bool success = false;
                Image& image = out.images[i];
                decode_one(*encoded[i], image, success);
                ok[i] = success ? 1 : 0;
                if (success && image.used_as_srgb)
                    image.srgb_mips = build_mip_chain(image.rgba, image.width, image.height, true);
                if (success && image.used_as_linear)
                    image.linear_mips = build_mip_chain(image.rgba, image.width, image.height, false);
            }
        }
    };
    size_t thread_count =
        std::min<size_t>(std::max(1u, std::thread::hardware_concurrency()), out.images.size());
    std::vector<std::jthread> threads;
    for (size_t t = 1; t < thread_count; ++t) {
        threads.emplace_back(worker);
    }
    worker();
    threads.clear(); // joins

    for (size_t i = 0; i < out.images.size(); ++i) {
        if (encoded[i] && !ok[i]) {
            ctx.warn(item("images", i),
                     "'" + out.images[i].name + "' failed to decode; using a neutral 1x1 image");
        }
        if (!ok[i]) {
            fill_fallback(out.images[i], normal_map[i]);
        }
    }
}

} // namespace scene::gltf
