#include "scene/import/image_decode.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <thread>

#include "image/texture_codec.h"
#include "scene/import/mipmaps.h"

namespace scene::import {

namespace {

// KHR_texture_basisu's images are KTX2 files (Basis Universal payload), which no Debian
// package decodes.
bool is_ktx2(std::span<const uint8_t> bytes, const std::string& mime_type) {
    static constexpr std::array<uint8_t, 12> magic{0xAB, 'K',  'T',  'X',  ' ',  '2',
                                                   '0',  0xBB, '\r', '\n', 0x1A, '\n'};
    return mime_type == "image/ktx2" ||
           (bytes.size() >= magic.size() && std::equal(magic.begin(), magic.end(), bytes.begin()));
}

void fill_fallback(Image& image, bool normal_map) {
    image.width = 1;
    image.height = 1;
    image.source = "fallback";
    // A flat tangent-space normal for normal maps; white (the factor alone) for colour maps.
    image.rgba = normal_map ? base::PixelBytes{128, 128, 255, 255} : base::PixelBytes{255, 255, 255, 255};
}

// Decodes into image.rgba at the size its header gave; false (and no pixels) when that fails.
bool decode_one(const EncodedImage& encoded, const image::TextureHeader& header, Image& image) {
    image.rgba.resize(size_t(header.width) * header.height * 4); // uninitialised: the decoder writes all
    if (image::decode_texture(encoded.bytes, header, image.rgba)) {
        return true;
    }
    base::PixelBytes().swap(image.rgba);
    return false;
}

} // namespace

std::optional<EncodedImage> ImageFiles::read(const Context& ctx, const std::string& where,
                                             const std::filesystem::path& file) {
    std::error_code error;
    const std::filesystem::path key = std::filesystem::weakly_canonical(file, error);
    auto found = read_.find(error ? file : key);
    if (found == read_.end()) {
        std::optional<std::vector<uint8_t>> bytes = folder_.read(ctx, where, file, limits_.max_total_bytes);
        if (!bytes)
            return std::nullopt;
        bytes_used_ += bytes->size();
        if (bytes_used_ > limits_.max_total_bytes)
            ctx.fail(where, "the image files and buffers read so far exceed the limit of " +
                                std::to_string(limits_.max_total_bytes) + " bytes");
        found = read_.emplace(error ? file : key, std::make_shared<const std::vector<uint8_t>>(std::move(*bytes)))
                    .first;
    }
    EncodedImage image;
    image.file = found->second;
    image.bytes = *image.file;
    return image;
}

void decode_fetched_images(Context& ctx, std::vector<std::optional<EncodedImage>>& encoded,
                           const LoadOptions& options, uint64_t bytes_used, Model& out) {
    std::vector<bool> normal_map(out.images.size(), false);
    for (const Material& m : out.materials) {
        if (m.normal.valid()) {
            normal_map[out.textures[size_t(m.normal.texture)].image] = true;
        }
    }
    std::vector<image::TextureHeader> headers(out.images.size());
    for (size_t i = 0; i < out.images.size(); ++i) {
        if (!encoded[i]) {
            continue;
        }
        bool used = out.images[i].used_as_srgb || out.images[i].used_as_linear;
        const std::string& mime_type = encoded[i]->mime_type;
        // Check the header's claims before any pixel memory is allocated.
        std::span<const uint8_t> bytes = encoded[i]->bytes;
        if (is_ktx2(bytes, mime_type)) {
            if (used) {
                ctx.warn(item("images", i), "'" + out.images[i].name +
                                                "' is a KTX2 image (KHR_texture_basisu), which cannot be "
                                                "decoded here; using a neutral 1x1 image");
            }
            encoded[i].reset();
            continue;
        }
        std::optional<image::TextureHeader> header = image::read_texture_header(bytes, mime_type);
        if (!header) {
            ctx.warn(item("images", i), "'" + out.images[i].name + "' is not an image " +
                                            image::codec_library(image::texture_codec(bytes, mime_type)) +
                                            " can read; using a neutral 1x1 image");
            encoded[i].reset();
            continue;
        }
        uint64_t pixels = uint64_t(header->width) * uint64_t(header->height);
        if (pixels > options.limits.max_image_pixels) {
            ctx.fail(item("images", i), std::to_string(header->width) + "x" + std::to_string(header->height) +
                                            " pixels exceed the limit of " +
                                            std::to_string(options.limits.max_image_pixels));
        }
        // What a used image keeps: its pixels and a mip chain for each way it is sampled.
        const uint64_t chains = uint64_t(out.images[i].used_as_srgb) + uint64_t(out.images[i].used_as_linear);
        bytes_used += used ? pixels * 4 + chains * mip_chain_bytes(header->width, header->height) : 0;
        if (bytes_used > options.limits.max_total_bytes) {
            ctx.fail(item("images", i), "decoded images with their mips, image files and buffers exceed the limit of " +
                                            std::to_string(options.limits.max_total_bytes) + " bytes");
        }
        out.images[i].width = header->width;
        out.images[i].height = header->height;
        headers[i] = *header;
    }

    // Largest files first: the threads then finish close together (the helmet's progressive
    // metal-roughness JPEG alone takes longer than three of its other images).
    std::vector<size_t> order(out.images.size());
    for (size_t i = 0; i < order.size(); ++i) {
        order[i] = i;
    }
    auto encoded_size = [&](size_t i) { return encoded[i] ? encoded[i]->bytes.size() : 0; };
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return encoded_size(a) > encoded_size(b); });
    std::vector<char> ok(out.images.size(), 0);
    std::atomic<size_t> next{0};
    auto worker = [&] {
        for (size_t n = next++; n < order.size(); n = next++) {
            size_t i = order[n];
            // An image no material slot uses (e.g. an occlusion map) keeps the size from its
            // header but is not decoded: decode time and memory go only to what is drawn.
            if (!out.images[i].used_as_srgb && !out.images[i].used_as_linear) {
                ok[i] = 1;
            } else if (encoded[i]) {
                Image& image = out.images[i];
                bool success = decode_one(*encoded[i], headers[i], image);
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

} // namespace scene::import
