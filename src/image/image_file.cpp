#include "image/image_file.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <zlib.h>

#include "base/input_error.h"
#include "base/input_file.h"
#include "base/output_file.h"
#include "image/png_chunks.h"
#include "image/texture_codec.h"

namespace image {
namespace {

// Larger images are refused before decoding, so a forged header cannot make us allocate gigabytes.
constexpr uint32_t MAX_DIMENSION = 16384;

// Compressed data is emitted as one IDAT chunk per buffer fill, so memory stays bounded for any size.
constexpr size_t IDAT_BUFFER_SIZE = 256 * 1024;

constexpr uint8_t PNG_FILTER_UP = 2;

void put_u32_be(uint8_t* out, uint32_t value) {
    out[0] = static_cast<uint8_t>(value >> 24);
    out[1] = static_cast<uint8_t>(value >> 16);
    out[2] = static_cast<uint8_t>(value >> 8);
    out[3] = static_cast<uint8_t>(value);
}

uint32_t get_u32_be(const uint8_t* in) {
    return uint32_t{in[0]} << 24 | uint32_t{in[1]} << 16 | uint32_t{in[2]} << 8 | uint32_t{in[3]};
}

// Write errors are sticky in the OutputFile and reported by commit(), which keeps the encoder linear.
void write_chunk(base::OutputFile& file, const char (&type)[5], std::span<const uint8_t> data) {
    std::array<uint8_t, 4> length{};
    put_u32_be(length.data(), static_cast<uint32_t>(data.size()));
    file.write(length);
    file.write(std::span(reinterpret_cast<const uint8_t*>(type), 4));
    file.write(data);
    uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(type), 4);
    crc = crc32(crc, data.data(), static_cast<uInt>(data.size()));
    std::array<uint8_t, 4> crc_bytes{};
    put_u32_be(crc_bytes.data(), static_cast<uint32_t>(crc));
    file.write(crc_bytes);
}

class Deflater {
public:
    Deflater() {
        // Z_BEST_SPEED: at 1080p it is several times faster than stb's encoder and still smaller.
        if (deflateInit2(&stream_, Z_BEST_SPEED, Z_DEFLATED, 15, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
            throw std::bad_alloc();
        }
    }
    ~Deflater() { deflateEnd(&stream_); }
    Deflater(const Deflater&) = delete;
    Deflater& operator=(const Deflater&) = delete;

    // Feeds `input` (mutable only because zlib's next_in is not const) and writes each full
    // output buffer as an IDAT chunk; `last` finishes the stream.
    void compress(base::OutputFile& file, std::span<uint8_t> input, bool last) {
        stream_.next_in = input.data();
        stream_.avail_in = static_cast<uInt>(input.size());
        const int flush = last ? Z_FINISH : Z_NO_FLUSH;
        int result = Z_OK;
        do {
            stream_.next_out = buffer_.data() + used_;
            stream_.avail_out = static_cast<uInt>(buffer_.size() - used_);
            result = deflate(&stream_, flush);
            used_ = buffer_.size() - stream_.avail_out;
            if (used_ == buffer_.size() || (result == Z_STREAM_END && used_ > 0)) {
                write_chunk(file, "IDAT", std::span(buffer_.data(), used_));
                used_ = 0;
            }
        } while (stream_.avail_in > 0 || (last && result != Z_STREAM_END));
    }

private:
    z_stream stream_{};
    std::array<uint8_t, IDAT_BUFFER_SIZE> buffer_{};
    size_t used_ = 0;
};

// No ancillary chunks (no time, no gamma), so the same pixels always give the same bytes.
void encode_png(base::OutputFile& file, const Rgba8Image& image) {
    file.write(PNG_SIGNATURE);

    std::array<uint8_t, 13> header{};
    put_u32_be(&header[0], image.width);
    put_u32_be(&header[4], image.height);
    header[8] = 8;  // bits per channel
    header[9] = 6;  // colour type RGBA
    header[10] = 0; // deflate
    header[11] = 0; // adaptive filtering with the five basic filters
    header[12] = 0; // not interlaced
    write_chunk(file, "IHDR", header);

    // One fixed filter: Up suits rendered frames (vertically coherent shading) and, measured at
    // 1080p, was both the fastest and the smallest of None/Sub/Up/Paeth with Z_BEST_SPEED.
    const size_t stride = size_t{image.width} * 4;
    std::vector<uint8_t> row(stride + 1);
    row[0] = PNG_FILTER_UP;
    auto deflater = std::make_unique<Deflater>();
    for (uint32_t y = 0; y < image.height; ++y) {
        const uint8_t* current = image.pixels.data() + y * stride;
        if (y == 0) {
            std::memcpy(row.data() + 1, current, stride); // the row above the first counts as zeros
        } else {
            const uint8_t* above = current - stride;
            for (size_t i = 0; i < stride; ++i) {
                row[i + 1] = static_cast<uint8_t>(current[i] - above[i]);
            }
        }
        deflater->compress(file, row, y + 1 == image.height);
    }
    write_chunk(file, "IEND", {});
}

} // namespace

void write_png(const std::filesystem::path& path, const Rgba8Image& image) {
    if (image.width == 0 || image.height == 0 || image.width > MAX_DIMENSION ||
        image.height > MAX_DIMENSION || image.pixels.size() != size_t{image.width} * image.height * 4) {
        throw std::invalid_argument("write_png: image size does not match its pixels or the PNG limits");
    }
    base::OutputFile file(path);
    encode_png(file, image);
    file.commit();
}

Rgba8Image read_png(const std::filesystem::path& path) {
    const std::string name = path.string();
    std::optional<base::InputFile> file = base::InputFile::open(path);
    if (!file) {
        throw base::InputError(name + ": cannot read file"); // missing, a folder, a FIFO or a device
    }
    std::vector<uint8_t> bytes;
    if (!file->read_all(bytes)) {
        throw base::InputError(name + ": cannot read file");
    }
    if (!is_png(bytes)) {
        throw base::InputError(name + ": not a PNG file");
    }
    // IHDR must come first (PNG specification, 5.6): the size is checked before anything is
    // allocated, and reported as such.
    if (bytes.size() < 24 || std::memcmp(&bytes[12], "IHDR", 4) != 0) {
        throw base::InputError(name + ": corrupt PNG (no IHDR chunk)");
    }
    const uint32_t header_width = get_u32_be(&bytes[16]);
    const uint32_t header_height = get_u32_be(&bytes[20]);
    if (header_width > MAX_DIMENSION || header_height > MAX_DIMENSION) {
        throw base::InputError(name + ": image too large (" + std::to_string(header_width) + "x" +
                               std::to_string(header_height) + ", limit " + std::to_string(MAX_DIMENSION) +
                               "x" + std::to_string(MAX_DIMENSION) + ")");
    }
    if (!png_chunks_fit(bytes)) {
        throw base::InputError(name + ": corrupt PNG (a chunk runs past the end of the file)");
    }

    // libspng, as for textures: it inflates only what the image needs, so an IDAT that inflates to
    // gigabytes behind a 1x1 header costs nothing.
    const std::optional<TextureHeader> header = read_texture_header(bytes, "image/png");
    Rgba8Image image;
    if (header) {
        image.width = header->width;
        image.height = header->height;
        image.pixels.resize(size_t{image.width} * image.height * 4);
    }
    if (!header || !decode_texture(bytes, *header, image.pixels)) {
        throw base::InputError(name + ": corrupt PNG (libspng cannot decode it)");
    }
    return image;
}

} // namespace image
