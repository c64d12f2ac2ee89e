// libFuzzer target: texture decoding (image/texture_codec.h: libjpeg-turbo, libspng, libwebp,
// stb_image) as the loaders use it: the header first, its size held to the fuzz limit, then the
// pixels into a buffer of exactly that size.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "fuzz_gltf_common.h"
#include "image/texture_codec.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const uint64_t max_pixels = fuzz::fuzz_options().limits.max_image_pixels;
    std::span<const uint8_t> bytes(data, size);
    std::optional<image::TextureHeader> header = image::read_texture_header(bytes, "");
    if (!header || uint64_t(header->width) * header->height > max_pixels)
        return 0;
    std::vector<uint8_t> rgba(size_t(header->width) * header->height * 4);
    image::decode_texture(bytes, *header, rgba);
    return 0;
}
