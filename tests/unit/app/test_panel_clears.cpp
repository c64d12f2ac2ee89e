// The panel's clear planning (app/panel_clears.h): which of ImGui's rectangles are cleared rather
// than drawn. Shapes are drawn into ImGui's background list in a real ImGui frame.
#include <vector>

#include <gtest/gtest.h>
#include <imgui.h>

#include "app/panel_clears.h"
#include "base/srgb.h"

namespace {

constexpr VkExtent2D TARGET{640, 480};
constexpr ImU32 BLUE = IM_COL32(51, 102, 153, 255);

class PanelClears : public ::testing::Test {
protected:
    // `scale`: the framebuffer's pixels per display point (above 1 on a HiDPI screen).
    explicit PanelClears(float scale = 1.0f) {
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;
        io.DisplaySize = ImVec2(float(TARGET.width) / scale, float(TARGET.height) / scale);
        io.DisplayFramebufferScale = ImVec2(scale, scale);
        io.DeltaTime = 1.0f / 60.0f;
        unsigned char* pixels = nullptr;
        int width = 0, height = 0;
        io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
        ImGui::NewFrame();
    }
    ~PanelClears() override { ImGui::DestroyContext(); }

    ImDrawList& list() { return *ImGui::GetBackgroundDrawList(); }

    app::PanelClearPlan plan() {
        ImGui::Render();
        return app::plan_panel_clears(*ImGui::GetDrawData(), TARGET, ImGui::GetIO().Fonts->TexUvWhitePixel);
    }
};

void expect_rect(const VkRect2D& rect, int32_t x, int32_t y, uint32_t width, uint32_t height) {
    EXPECT_EQ(rect.offset.x, x);
    EXPECT_EQ(rect.offset.y, y);
    EXPECT_EQ(rect.extent.width, width);
    EXPECT_EQ(rect.extent.height, height);
}

TEST_F(PanelClears, OpaqueRectangleIsClearedWithItsLinearColour) {
    list().AddRectFilled(ImVec2(10, 20), ImVec2(110, 70), BLUE);
    const app::PanelClearPlan result = plan();
    ASSERT_EQ(result.clears.size(), 1u);
    expect_rect(result.clears[0].rect, 10, 20, 100, 50);
    EXPECT_FLOAT_EQ(result.clears[0].colour.float32[0], float(base::srgb_to_linear(51 / 255.0)));
    EXPECT_FLOAT_EQ(result.clears[0].colour.float32[1], float(base::srgb_to_linear(102 / 255.0)));
    EXPECT_FLOAT_EQ(result.clears[0].colour.float32[2], float(base::srgb_to_linear(153 / 255.0)));
    EXPECT_EQ(result.clears[0].colour.float32[3], 1.0f);
    EXPECT_EQ(result.cleared_indices, std::vector<uint32_t>{0});
}

TEST_F(PanelClears, RectanglesThatMustBeShadedAreDrawn) {
    list().AddRectFilled(ImVec2(10, 20), ImVec2(110, 70), IM_COL32(51, 102, 153, 254)); // blended
    list().AddRectFilled(ImVec2(10.5f, 100), ImVec2(110.5f, 150), BLUE);                 // half pixels
    list().AddRectFilled(ImVec2(200, 20), ImVec2(231, 52), BLUE);                        // 31x32: too small
    list().AddRectFilled(ImVec2(300, 20), ImVec2(400, 70), BLUE, 6.0f);                  // rounded
    list().AddRectFilledMultiColor(ImVec2(300, 100), ImVec2(400, 150), BLUE, BLUE, BLUE, IM_COL32_WHITE);
    const app::PanelClearPlan result = plan();
    EXPECT_TRUE(result.clears.empty());
    EXPECT_TRUE(result.cleared_indices.empty());
}

TEST_F(PanelClears, SmallestClearedRectangle) {
    list().AddRectFilled(ImVec2(200, 20), ImVec2(232, 52), BLUE); // 32x32 = MIN_CLEARED_PIXELS
    EXPECT_EQ(plan().clears.size(), 1u);
}

TEST_F(PanelClears, RectangleOverEarlierTrianglesIsDrawnInOrder) {
    list().AddText(ImVec2(20, 30), IM_COL32_WHITE, "under");
    list().AddRectFilled(ImVec2(10, 20), ImVec2(110, 70), BLUE);       // over the text: drawn
    list().AddRectFilled(ImVec2(10, 100), ImVec2(110, 150), BLUE);     // beside it: cleared
    list().AddRectFilled(ImVec2(60, 120), ImVec2(160, 170), IM_COL32(200, 0, 0, 255)); // over a cleared one
    const app::PanelClearPlan result = plan();
    ASSERT_EQ(result.clears.size(), 2u);
    expect_rect(result.clears[0].rect, 10, 100, 100, 50);
    expect_rect(result.clears[1].rect, 60, 120, 100, 50);
    // The text's quads and the covering rectangle come first in the index buffer.
    const uint32_t text_indices = 5 * 6;
    EXPECT_EQ(result.cleared_indices, (std::vector<uint32_t>{text_indices + 6, text_indices + 12}));
}

TEST_F(PanelClears, ClearStaysInsideTheClipRectangle) {
    list().PushClipRect(ImVec2(0, 0), ImVec2(50, 40));
    list().AddRectFilled(ImVec2(10, 20), ImVec2(110, 70), BLUE);
    list().PopClipRect();
    list().PushClipRect(ImVec2(500, 0), ImVec2(640, 480));
    list().AddRectFilled(ImVec2(10, 100), ImVec2(110, 150), BLUE); // all outside its clip
    list().PopClipRect();
    const app::PanelClearPlan result = plan();
    ASSERT_EQ(result.clears.size(), 1u);
    expect_rect(result.clears[0].rect, 10, 20, 40, 20);
    EXPECT_EQ(result.cleared_indices, (std::vector<uint32_t>{0, 6})); // neither is drawn
}

TEST_F(PanelClears, IndicesCountAcrossDrawLists) {
    list().AddRectFilled(ImVec2(10, 20), ImVec2(110, 70), IM_COL32(51, 102, 153, 128));
    ImGui::GetForegroundDrawList()->AddRectFilled(ImVec2(10, 100), ImVec2(110, 150), BLUE);
    const app::PanelClearPlan result = plan();
    ASSERT_EQ(result.clears.size(), 1u);
    expect_rect(result.clears[0].rect, 10, 100, 100, 50);
    EXPECT_EQ(result.cleared_indices, std::vector<uint32_t>{6});
}

class PanelClearsHiDpi : public PanelClears {
protected:
    PanelClearsHiDpi() : PanelClears(2.0f) {}
};

TEST_F(PanelClearsHiDpi, RectanglesAreInFramebufferPixels) {
    list().AddRectFilled(ImVec2(10, 20), ImVec2(110, 70), BLUE);
    list().AddRectFilled(ImVec2(10.5f, 100), ImVec2(110.5f, 150), BLUE); // whole pixels at 2x
    list().PushClipRect(ImVec2(200, 0), ImVec2(230, 40));
    list().AddRectFilled(ImVec2(200, 20), ImVec2(300, 70), BLUE);
    list().PopClipRect();
    const app::PanelClearPlan result = plan();
    ASSERT_EQ(result.clears.size(), 3u);
    expect_rect(result.clears[0].rect, 20, 40, 200, 100);
    expect_rect(result.clears[1].rect, 21, 200, 200, 100);
    expect_rect(result.clears[2].rect, 400, 40, 60, 40); // its clip rectangle, scaled too
}

} // namespace
