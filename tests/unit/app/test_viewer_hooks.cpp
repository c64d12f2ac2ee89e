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
    options.resize_at = {"3:200x120", "12:320x180"};
    EXPECT_EQ(app::frame_hooks_end(options), 12u);
    options.drop_at = {"20:model.gltf"};
    options.save_scene_at = {"15:scene.json"};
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

TEST(ViewerHooks, HookPathMatchesItsFrameOnly) {
    EXPECT_EQ(app::hook_path("3:a/b.gltf", 3), "a/b.gltf");
    EXPECT_EQ(app::hook_path("3:c:/d.json", 3), "c:/d.json");
    EXPECT_FALSE(app::hook_path("3:a.gltf", 4));
    EXPECT_FALSE(app::hook_path("a.gltf", 3));
}

} // namespace
