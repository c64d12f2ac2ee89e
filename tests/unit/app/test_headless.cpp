// The headless path end to end, in-process: the default scene renders a real picture.
#include <set>

#include <gtest/gtest.h>

#include "app/headless.h"

namespace {

TEST(Headless, DefaultSceneIsNotBlank) {
    app::SceneOptions options;
    options.size = "160x90";
    options.time = 1.0;
    app::LoadedScene scene = app::load_scene(options);
    std::atomic<uint32_t> messages{0};
    image::Rgba8Image image;
    {
        vk::ContextOptions context = app::context_options(options);
        context.validation_messages = &messages;
        app::HeadlessSession session(scene, context);
        session.draw(options.time, true);
        session.read_pixels(image);
    }
    ASSERT_EQ(image.width, 160u);
    ASSERT_EQ(image.height, 90u);
    std::set<uint32_t> colours;
    uint32_t opaque = 0;
    for (size_t i = 0; i < image.pixels.size(); i += 4) {
        colours.insert(image.pixels[i] | image.pixels[i + 1] << 8 | image.pixels[i + 2] << 16);
        opaque += image.pixels[i + 3] == 255;
    }
    // A textured, lit scene has hundreds of distinct colours; a blank or clear-only frame has one.
    EXPECT_GT(colours.size(), 500u);
    EXPECT_EQ(opaque, image.width * image.height);
    EXPECT_EQ(messages.load(), 0u);
}

} // namespace
