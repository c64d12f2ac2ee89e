// app::FrameOutput: a sequence's file names from its %d pattern, and the patterns it refuses.
#include <string>

#include <gtest/gtest.h>

#include "app/frame_output.h"
#include "base/input_error.h"

namespace {

std::string refusal(const std::string& pattern) {
    try {
        app::FrameOutput(pattern, 2, "--output");
    } catch (const base::InputError& e) {
        return e.what();
    }
    return "";
}

TEST(FrameOutput, NamesEachFrameFromThePattern) {
    EXPECT_EQ(app::FrameOutput("out_%04d.png", 3, "-o").path(7), "out_0007.png");
    EXPECT_EQ(app::FrameOutput("out_%d.png", 3, "-o").path(12), "out_12.png");
    EXPECT_EQ(app::FrameOutput("%3d.png", 3, "-o").path(5), "  5.png");
    EXPECT_EQ(app::FrameOutput("100%%_%02d%%.png", 3, "-o").path(1), "100%_01%.png");
    // A single frame's path is taken as written.
    EXPECT_EQ(app::FrameOutput("one_%d.png", 1, "-o").path(4), "one_%d.png");
}

// Wide conversions give every digit: a name cut short would make every frame the same file.
TEST(FrameOutput, WideConversionsAreNotCutShort) {
    EXPECT_EQ(app::FrameOutput("w_%040d.png", 2, "-o").path(3), "w_" + std::string(39, '0') + "3.png");
    EXPECT_EQ(app::FrameOutput("w_%099d.png", 2, "-o").path(3), "w_" + std::string(98, '0') + "3.png");
    EXPECT_NE(app::FrameOutput("w_%099d.png", 2, "-o").path(0), app::FrameOutput("w_%099d.png", 2, "-o").path(1));
}

// Patterns of any length are read in one pass (no recursion that a long name could exhaust).
TEST(FrameOutput, LongPatternsAreReadInOnePass) {
    const std::string text(20000, 'a');
    EXPECT_EQ(app::FrameOutput(text + "%d.png", 2, "-o").path(1), text + "1.png");
    EXPECT_EQ(refusal(text + ".png"),
              "--output: with --frames 2 the path needs one %d-style frame number, e.g. out_%04d.png");
}

TEST(FrameOutput, RefusesPatternsWithoutExactlyOneConversion) {
    const std::string message = "--output: with --frames 2 the path needs one %d-style frame number, e.g. out_%04d.png";
    for (const char* pattern : {"out.png", "a_%d_%d.png", "a_%x.png", "a_%s.png", "a_%100d.png", "a_%", "a_%%d.png"})
        EXPECT_EQ(refusal(pattern), message) << pattern;
}

} // namespace
