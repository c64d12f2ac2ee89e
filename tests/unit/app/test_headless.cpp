// The headless path end to end, in-process: the built-in default scene, loaded as the commands
// load it and drawn through app::HeadlessSession, is a real picture.
#include <atomic>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "app/headless.h"

namespace {

constexpr uint32_t WIDTH = 320;
constexpr uint32_t HEIGHT = 180;

TEST(HeadlessSession, DefaultSceneIsNotBlank) {
    app::SceneOptions options;
    options.size = std::to_string(WIDTH) + "x" + std::to_string(HEIGHT);
    app::LoadedScene scene = app::load_scene(options);
    std::atomic<uint32_t> messages{0}; // outlives the session: the layer reports until the end
    image::Rgba8Image image;
    {
        vk::ContextOptions context = app::context_options(options); // VKPHONG_VALIDATION=1 in CTest
        context.validation_messages = &messages;                    // this session's own count
        app::HeadlessSession session(scene, context);
        session.draw(13.0, true); // the crates' lit and unlit faces, the floor and the light's cube
        session.read_pixels(image);
    }
    EXPECT_EQ(messages.load(), 0u) << "the validation layer reported messages (see stderr)";
    std::set<uint32_t> colours;
    uint32_t opaque = 0;
    for (size_t i = 0; i < image.pixels.size(); i += 4) {
        colours.insert(image.pixels[i] | image.pixels[i + 1] << 8 | image.pixels[i + 2] << 16);
        opaque += image.pixels[i + 3] == 255;
    }
    // A textured, lit scene has hundreds of distinct colours; a blank or clear-only frame has one.
    EXPECT_GT(colours.size(), 500u);
    EXPECT_EQ(opaque, WIDTH * HEIGHT);
}

} // namespace
