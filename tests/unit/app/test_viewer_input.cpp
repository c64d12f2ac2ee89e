// The key names the viewer's --key-at hook takes (docs/command-line.md, vkphong view).
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include "app/viewer_input.h"

namespace {

TEST(ViewerInput, KeyNames) {
    struct Case {
        const char* name;
        int key;
        int mods;
    };
    for (const Case& c : {Case{"a", GLFW_KEY_A, 0}, Case{"z", GLFW_KEY_Z, 0}, Case{"0", GLFW_KEY_0, 0},
                          Case{"9", GLFW_KEY_9, 0}, Case{"[", GLFW_KEY_LEFT_BRACKET, 0},
                          Case{"]", GLFW_KEY_RIGHT_BRACKET, 0}, Case{"space", GLFW_KEY_SPACE, 0},
                          Case{"tab", GLFW_KEY_TAB, 0}, Case{"esc", GLFW_KEY_ESCAPE, 0},
                          Case{"ctrl+r", GLFW_KEY_R, GLFW_MOD_CONTROL}}) {
        std::optional<app::KeyPress> press = app::parse_key_name(c.name);
        ASSERT_TRUE(press) << c.name;
        EXPECT_EQ(press->key, c.key) << c.name;
        EXPECT_EQ(press->mods, c.mods) << c.name;
    }
    for (const char* bad : {"", "A", "ab", "ctrl+", "ctrl+ctrl+r", "f1", " a", "shift+a"})
        EXPECT_FALSE(app::parse_key_name(bad)) << "'" << bad << "'";
}

} // namespace
