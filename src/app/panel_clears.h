// Which of the panel's rectangles are cleared rather than shaded. On lavapipe the panel
// costs what its pixels cost, and most of them belong to a few opaque, untextured rectangles (the
// window's background, the section headers, the graphs' frames). A vkCmdClearAttachments of those
// is a fill; their triangles are then left out of the draw.
#pragma once
#include <optional>
#include <vector>

#include <vulkan/vulkan.h>

#include <imgui.h>

namespace app {

// Where ImGui's display coordinates land in the target: (p - DisplayPos) * FramebufferScale, the
// scale being above 1 on a HiDPI screen, whose framebuffer has more pixels than its window points.
struct PanelPixels {
    explicit PanelPixels(const ImDrawData& draw_data)
        : origin(draw_data.DisplayPos), scale(draw_data.FramebufferScale) {}
    ImVec2 operator()(ImVec2 p) const { return {(p.x - origin.x) * scale.x, (p.y - origin.y) * scale.y}; }
    ImVec2 origin;
    ImVec2 scale;
};

// A draw command's clip rectangle in the target's pixels, widened to whole pixels and clamped to
// the target; none when nothing of it is inside.
std::optional<VkRect2D> clip_rect(const ImDrawCmd& command, const PanelPixels& pixels, VkExtent2D extent);

struct PanelClear {
    VkRect2D rect;            // inside the target and its draw command's clip rectangle
    VkClearColorValue colour; // linear, as the panel's vertex shader makes the vertex colour
};

struct PanelClearPlan {
    std::vector<PanelClear> clears; // in draw order: recorded before any triangle
    // Where each cleared rectangle's six indices start in the uploaded index buffer (every list's
    // indices one after the other): the upload makes those two triangles degenerate.
    std::vector<uint32_t> cleared_indices;
};

// The rectangles that can be cleared before the panel's triangles are drawn with the same result:
// two triangles forming one axis-aligned rectangle on whole target pixels, of one opaque colour, sampling
// the font atlas's white pixel (`white_uv`), at least MIN_CLEARED_PIXELS large, and not over
// anything drawn before them (clears keep their order among themselves; ImGui draws back to front).
PanelClearPlan plan_panel_clears(const ImDrawData& draw_data, VkExtent2D extent, ImVec2 white_uv);

// Below this a rectangle is cheaper to shade than to split off (a clear is a call of its own).
constexpr uint32_t MIN_CLEARED_PIXELS = 1024;

} // namespace app
