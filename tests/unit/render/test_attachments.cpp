// MSAA: the quad's two triangles seen obliquely, unlit (black) on a plain background. At one
// sample a pixel is covered or not, so every pixel is exactly one of the two colours; at four the
// pixels its slanted edges cross get the average of their samples, strictly between the two.
#include <atomic>
#include <cstdlib>

#include <gtest/gtest.h>

#include "lighting_quad.h"

namespace {

constexpr uint32_t SIZE = 96;

struct Counts {
    size_t background = 0, quad = 0, between = 0;
};

Counts classify(const image::Rgba8Image& image, const lighting::Rgb8& background) {
    Counts counts;
    for (size_t i = 0; i < size_t(image.width) * image.height; ++i) {
        const uint8_t* p = &image.pixels[i * 4];
        bool is_background = p[0] == background[0] && p[1] == background[1] && p[2] == background[2];
        bool is_quad = p[0] == 0 && p[1] == 0 && p[2] == 0;
        ++(is_background ? counts.background : is_quad ? counts.quad : counts.between);
    }
    return counts;
}

image::Rgba8Image render_oblique(uint32_t samples, const lighting::ScratchDir& dir) {
    std::atomic<uint32_t> messages{0};
    scene::SceneConfig config = lighting::base_config();
    config.camera.position = {1.1f, 0.6f, 2.4f}; // every edge of the quad slants across the pixel grid
    image::Rgba8Image image;
    {
        lighting::QuadSession session(lighting::write_quad({}, dir.path()), config, messages, SIZE,
                                      VkSampleCountFlagBits(samples));
        image = session.render(config, "samples" + std::to_string(samples));
    }
    EXPECT_EQ(messages.load(), 0u) << "the validation layer reported messages (see stderr)";
    return image;
}

TEST(Msaa, EdgesAreBlendedAtFourSamplesAndHardAtOne) {
    lighting::ScratchDir dir;
    // The background (0.1, 0.2, 0.3) as the sRGB target stores it.
    const lighting::Rgb8 background{89, 124, 149};

    Counts one = classify(render_oblique(1, dir), background);
    EXPECT_EQ(one.between, 0u) << "one sample: every pixel is the quad or the background";
    EXPECT_GT(one.quad, SIZE * SIZE / 4);
    EXPECT_GT(one.background, SIZE * SIZE / 8);

    Counts four = classify(render_oblique(4, dir), background);
    // The quad's outline is about 4 * 60 pixels long here; nearly every pixel it crosses is partly
    // covered. The interior and the background stay exact.
    EXPECT_GT(four.between, 150u);
    EXPECT_LT(four.between, 400u);
    EXPECT_GT(four.quad, one.quad - four.between);
    EXPECT_GT(four.background, one.background - four.between);
}

} // namespace
