#include "image/hdr_file.h"

#include <memory>
#include <optional>
#include <string>

#include <stb_image.h>

#include "base/input_error.h"
#include "base/input_file.h"

namespace image {
namespace {

constexpr uint64_t MAX_SIDE = 16384; // as every other image vkphong reads
// 8192x4096, 512 MiB as float RGBA: stb decodes into a buffer of that size and the image is copied
// once, so a few bytes of header cannot ask for gigabytes (16384x16384 would be 4 GiB twice).
constexpr uint64_t MAX_PIXELS = 8192 * 4096;

} // namespace

HdrImage read_hdr(const std::filesystem::path& path) {
    const std::string name = path.string();
    std::optional<base::InputFile> file = base::InputFile::open(path);
    std::vector<uint8_t> bytes;
    if (!file || !file->read_all(bytes)) {
        throw base::InputError(name + ": cannot read file");
    }
    const auto* data = bytes.data();
    const int size = int(std::min<size_t>(bytes.size(), size_t(INT32_MAX)));
    if (!stbi_is_hdr_from_memory(data, size)) {
        throw base::InputError(name + ": not a Radiance HDR image (no #?RADIANCE or #?RGBE header)");
    }
    int width = 0, height = 0, channels = 0;
    // The header's size first, so that a huge claim allocates nothing.
    if (!stbi_info_from_memory(data, size, &width, &height, &channels)) {
        throw base::InputError(name + ": not a Radiance HDR image (" + stbi_failure_reason() + ")");
    }
    if (uint64_t(width) > MAX_SIDE || uint64_t(height) > MAX_SIDE || uint64_t(width) * uint64_t(height) > MAX_PIXELS) {
        throw base::InputError(name + ": image too large (" + std::to_string(width) + "x" +
                               std::to_string(height) + "; at most 16384 a side and " +
                               std::to_string(MAX_PIXELS) + " pixels)");
    }
    std::unique_ptr<float, void (*)(void*)> pixels(
        stbi_loadf_from_memory(data, size, &width, &height, &channels, 4), stbi_image_free);
    if (!pixels) {
        throw base::InputError(name + ": not a Radiance HDR image (" + stbi_failure_reason() + ")");
    }
    HdrImage image;
    image.width = uint32_t(width);
    image.height = uint32_t(height);
    image.rgba.assign(pixels.get(), pixels.get() + size_t(width) * size_t(height) * 4);
    return image;
}

} // namespace image
