// The viewer's automation hooks: until which frame the viewer must draw every frame for them, and
// the keys --key-at types, in time order (docs/command-line.md, vkphong view).
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include "app/viewer_hooks.h"

namespace {

TEST(ViewerHooks, FrameCountedHooksEndAtTheirLastFrame) {
    app::ViewOptions options;
    EXPECT_EQ(app::frame_hooks_end(options), 0u); // none: the viewer may rest from the start
    options.frames = 8;
    EXPECT_EQ(app::frame_hooks_end(options), 8u);
    options.resize_at = {{3, 200, 120}, {12, 320, 180}};
    EXPECT_EQ(app::frame_hooks_end(options), 12u);
    options.drop_at = {{20, "model.gltf"}};
    options.save_scene_at = {{15, "scene.json"}};
    options.reload_shaders_at = 9;
    options.iconify_at = 6;
    EXPECT_EQ(app::frame_hooks_end(options), 20u);
    options.panel_edits_at = 20; // applied while the frame after 20 is drawn
    EXPECT_EQ(app::frame_hooks_end(options), 21u);
    options.cycle_every = 10;
    EXPECT_EQ(app::frame_hooks_end(options), UINT32_MAX);
}

TEST(ViewerHooks, TimedKeysInTimeOrder) {
    const std::vector<app::TimedKey> keys = app::timed_keys({"2.5:p", "0.5:ctrl+r", "2.5:1", "1:space"});
    ASSERT_EQ(keys.size(), 4u);
    EXPECT_EQ(keys[0].name, "ctrl+r");
    EXPECT_EQ(keys[0].key.key, GLFW_KEY_R);
    EXPECT_EQ(keys[0].key.mods, GLFW_MOD_CONTROL);
    EXPECT_DOUBLE_EQ(keys[1].at, 1.0);
    EXPECT_EQ(keys[1].key.key, GLFW_KEY_SPACE);
    EXPECT_EQ(keys[2].name, "p"); // the same time: the command line's order
    EXPECT_EQ(keys[3].name, "1");
    EXPECT_DOUBLE_EQ(keys[3].at, 2.5);
}

TEST(ViewerHooks, FrameHooksParseDigitsOnly) {
    using app::PathHook;
    using app::ResizeHook;
    EXPECT_EQ(app::parse_resize_hook("3:200x120"), (ResizeHook{3, 200, 120}));
    EXPECT_EQ(app::parse_resize_hook("0:1x1"), (ResizeHook{0, 1, 1}));
    for (const char* bad : {"3:0x120", "3:200x", "3:200x120x", "+3:200x120", " 3:200x120", "3:200 x120", "200x120",
                            "3:", "1234567890:2x2", "3:123456x2"})
        EXPECT_FALSE(app::parse_resize_hook(bad)) << bad;
    EXPECT_EQ(app::parse_path_hook("3:a/b.gltf"), (PathHook{3, "a/b.gltf"}));
    EXPECT_EQ(app::parse_path_hook("02:c:/d.json"), (PathHook{2, "c:/d.json"})); // the first colon ends FRAME
    for (const char* bad : {"a.gltf", "3:", ":a.gltf", "-1:a.gltf", "x:a.gltf"})
        EXPECT_FALSE(app::parse_path_hook(bad)) << bad;
}

} // namespace
