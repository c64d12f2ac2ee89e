#include "scene/import/mipmaps.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "base/srgb.h"

namespace scene {
namespace {

struct SrgbTables {
    std::array<float, 256> to_linear;
    std::array<float, 256> unorm;           // i / 255, the value of a linear channel
    std::array<uint8_t, 65536> from_linear; // indexed by linear value * 65535
};

const SrgbTables& srgb_tables() {
    static const SrgbTables tables = [] {
        SrgbTables t{};
        for (int i = 0; i < 256; ++i) {
            t.to_linear[size_t(i)] = float(base::srgb_to_linear(i / 255.0));
            t.unorm[size_t(i)] = float(i) / 255.0f;
        }
        for (int i = 0; i < 65536; ++i) {
            t.from_linear[size_t(i)] = uint8_t(std::lround(base::linear_to_srgb(i / 65535.0) * 255.0));
        }
        return t;
    }();
    return tables;
}

// The source texels one destination texel covers along an axis, with their overlap as weight.
// Halving an even side gives two taps of 1/2; an odd side (n = 2k + 1 to k) gives up to three,
// so every source texel counts and the image does not shift, as a GPU's scaled blit would.
struct Taps {
    uint32_t first = 0;
    uint32_t count = 0;
    float weight[3] = {};
};

std::vector<Taps> axis_taps(uint32_t source, uint32_t target) {
    std::vector<Taps> taps(target);
    double scale = double(source) / double(target);
    for (uint32_t i = 0; i < target; ++i) {
        double begin = i * scale, end = (i + 1) * scale;
        Taps& t = taps[i];
        t.first = uint32_t(begin);
        for (uint32_t j = t.first; j < source && j < end && t.count < 3; ++j) {
            double overlap = std::min<double>(j + 1, end) - std::max<double>(j, begin);
            t.weight[t.count++] = float(overlap / scale);
        }
    }
    return taps;
}

// Per channel: the value a texel's byte stands for (sRGB-decoded colour or plain unorm) and back.
struct ChannelCodec {
    const float* decode[4];
    bool srgb;

    explicit ChannelCodec(bool srgb_colour) : srgb(srgb_colour) {
        const SrgbTables& t = srgb_tables();
        const float* colour = srgb ? t.to_linear.data() : t.unorm.data();
        decode[0] = decode[1] = decode[2] = colour;
        decode[3] = t.unorm.data(); // alpha is always linear
    }

    // std::lround(p) for p >= 0 (p + 0.5 is exact in double), without a library call per channel.
    static uint32_t round(float p) { return uint32_t(double(p) + 0.5); }

    uint8_t encode(int channel, float sum) const {
        float v = std::clamp(sum, 0.0f, 1.0f);
        return srgb && channel < 3 ? srgb_tables().from_linear[round(v * 65535.0f)] : uint8_t(round(v * 255.0f));
    }
};

// Any ratio of sides (odd ones: up to three taps per axis).
void downsample(const uint8_t* src, uint32_t sw, uint32_t sh, uint8_t* dst, uint32_t dw, uint32_t dh,
                const ChannelCodec& codec) {
    std::vector<Taps> columns = axis_taps(sw, dw), rows = axis_taps(sh, dh);
    for (uint32_t y = 0; y < dh; ++y) {
        const Taps& ty = rows[y];
        for (uint32_t x = 0; x < dw; ++x) {
            const Taps& tx = columns[x];
            float sum[4] = {};
            for (uint32_t a = 0; a < ty.count; ++a) {
                for (uint32_t b = 0; b < tx.count; ++b) {
                    const uint8_t* texel = src + (size_t(ty.first + a) * sw + tx.first + b) * 4;
                    float w = ty.weight[a] * tx.weight[b];
                    for (int c = 0; c < 4; ++c)
                        sum[c] += w * codec.decode[c][texel[c]];
                }
            }
            uint8_t* out = dst + (size_t(y) * dw + x) * 4;
            for (int c = 0; c < 4; ++c)
                out[c] = codec.encode(c, sum[c]);
        }
    }
}

// Both sides exactly halved, nearly every level of a texture: four taps of weight 1/4, summed in
// the order downsample sums them, so the bytes are the same as its output.
void halve(const uint8_t* src, uint32_t sw, uint8_t* dst, uint32_t dw, uint32_t dh, const ChannelCodec& codec) {
    const size_t src_row = size_t(sw) * 4;
    for (uint32_t y = 0; y < dh; ++y) {
        const uint8_t* top = src + 2 * size_t(y) * src_row;
        const uint8_t* bottom = top + src_row;
        uint8_t* out = dst + size_t(y) * dw * 4;
        for (uint32_t x = 0; x < dw; ++x, top += 8, bottom += 8, out += 4) {
            for (int c = 0; c < 4; ++c) {
                const float* decode = codec.decode[c];
                float sum = 0.25f * decode[top[c]];
                sum += 0.25f * decode[top[4 + c]];
                sum += 0.25f * decode[bottom[c]];
                sum += 0.25f * decode[bottom[4 + c]];
                out[c] = codec.encode(c, sum);
            }
        }
    }
}

} // namespace

uint64_t mip_chain_bytes(uint32_t width, uint32_t height) {
    uint64_t total = 0;
    for (uint32_t w = width, h = height; w > 1 || h > 1;) {
        w = w > 1 ? w / 2 : 1;
        h = h > 1 ? h / 2 : 1;
        total += uint64_t(w) * h * 4;
    }
    return total;
}

base::PixelBytes build_mip_chain(std::span<const uint8_t> rgba, uint32_t width, uint32_t height, bool srgb) {
    uint32_t levels = 0;
    while (mip_size(width, levels) > 1 || mip_size(height, levels) > 1)
        ++levels;
    const ChannelCodec codec(srgb);
    base::PixelBytes chain(size_t(mip_chain_bytes(width, height))); // every byte written below
    const uint8_t* src = rgba.data();
    uint8_t* dst = chain.data();
    for (uint32_t level = 1; level <= levels; ++level) {
        uint32_t sw = mip_size(width, level - 1), sh = mip_size(height, level - 1);
        uint32_t dw = mip_size(width, level), dh = mip_size(height, level);
        if (sw == 2 * dw && sh == 2 * dh)
            halve(src, sw, dst, dw, dh, codec);
        else
            downsample(src, sw, sh, dst, dw, dh, codec);
        src = dst;
        dst += size_t(dw) * dh * 4;
    }
    return chain;
}

} // namespace scene
