#include "app/panel_clears.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "base/srgb.h"

namespace app {
namespace {

// A region in the target's pixels, [x0, x1) x [y0, y1).
struct PixelBox {
    float x0, y0, x1, y1;
    bool overlaps(const PixelBox& other) const {
        return other.x1 > x0 && other.x0 < x1 && other.y1 > y0 && other.y0 < y1;
    }
};

bool whole(float value) { return std::floor(value) == value; }

// The rectangle that the two triangles at `indices` fill, when they fill one that a clear can
// stand for: one opaque colour, the atlas's white pixel, whole-pixel edges (so that it covers
// exactly the pixels inside it, whatever the rasteriser does on its diagonal).
std::optional<PixelBox> opaque_rectangle(const ImDrawVert* vertices, const ImDrawIdx* indices,
                                         const PanelPixels& pixels, ImVec2 white_uv) {
    const ImU32 colour = vertices[indices[0]].col;
    if (((colour >> IM_COL32_A_SHIFT) & 0xFF) != 0xFF)
        return std::nullopt;
    PixelBox box{INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (int k = 0; k < 6; ++k) {
        const ImDrawVert& v = vertices[indices[k]];
        if (v.col != colour || v.uv.x != white_uv.x || v.uv.y != white_uv.y)
            return std::nullopt;
        const ImVec2 p = pixels(v.pos);
        box = {std::min(box.x0, p.x), std::min(box.y0, p.y), std::max(box.x1, p.x), std::max(box.y1, p.y)};
    }
    if (!(box.x0 < box.x1 && box.y0 < box.y1) || !whole(box.x0) || !whole(box.y0) || !whole(box.x1) ||
        !whole(box.y1))
        return std::nullopt;
    // Corners numbered x-bit then y-bit (0: x0,y0 ... 3: x1,y1). Three corners of a rectangle make
    // the half away from the fourth; two such halves fill it when their missing corners are opposite.
    int missing[2];
    for (int t = 0; t < 2; ++t) {
        unsigned seen = 0;
        for (int k = 0; k < 3; ++k) {
            const ImVec2 p = pixels(vertices[indices[3 * t + k]].pos);
            if ((p.x != box.x0 && p.x != box.x1) || (p.y != box.y0 && p.y != box.y1))
                return std::nullopt;
            seen |= 1u << ((p.x == box.x1 ? 1 : 0) | (p.y == box.y1 ? 2 : 0));
        }
        if (__builtin_popcount(seen) != 3)
            return std::nullopt;
        missing[t] = __builtin_ctz(~seen & 0xFu);
    }
    if ((missing[0] ^ missing[1]) != 3)
        return std::nullopt;
    return box;
}

PixelBox triangle_box(const ImDrawVert* vertices, const ImDrawIdx* indices, const PanelPixels& pixels) {
    PixelBox box{INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (int k = 0; k < 3; ++k) {
        const ImVec2 p = pixels(vertices[indices[k]].pos);
        box = {std::min(box.x0, p.x), std::min(box.y0, p.y), std::max(box.x1, p.x), std::max(box.y1, p.y)};
    }
    return box;
}

PixelBox intersection(const PixelBox& a, const VkRect2D& b) {
    return {std::max(a.x0, float(b.offset.x)), std::max(a.y0, float(b.offset.y)),
            std::min(a.x1, float(b.offset.x) + float(b.extent.width)),
            std::min(a.y1, float(b.offset.y) + float(b.extent.height))};
}

VkClearColorValue linear_colour(ImU32 colour) {
    VkClearColorValue value{};
    value.float32[0] = float(base::srgb_to_linear(((colour >> IM_COL32_R_SHIFT) & 0xFF) / 255.0));
    value.float32[1] = float(base::srgb_to_linear(((colour >> IM_COL32_G_SHIFT) & 0xFF) / 255.0));
    value.float32[2] = float(base::srgb_to_linear(((colour >> IM_COL32_B_SHIFT) & 0xFF) / 255.0));
    value.float32[3] = 1.0f;
    return value;
}

} // namespace

std::optional<VkRect2D> clip_rect(const ImDrawCmd& command, const PanelPixels& pixels, VkExtent2D extent) {
    const ImVec2 min = pixels(ImVec2(command.ClipRect.x, command.ClipRect.y));
    const ImVec2 max = pixels(ImVec2(command.ClipRect.z, command.ClipRect.w));
    const float x0 = std::max(std::floor(min.x), 0.0f);
    const float y0 = std::max(std::floor(min.y), 0.0f);
    const float x1 = std::min(std::ceil(max.x), float(extent.width));
    const float y1 = std::min(std::ceil(max.y), float(extent.height));
    if (x1 <= x0 || y1 <= y0)
        return std::nullopt;
    return VkRect2D{{int32_t(x0), int32_t(y0)}, {uint32_t(x1 - x0), uint32_t(y1 - y0)}};
}

PanelClearPlan plan_panel_clears(const ImDrawData& draw_data, VkExtent2D extent, ImVec2 white_uv) {
    PanelClearPlan plan;
    std::vector<PixelBox> drawn; // what the triangles kept in the draw cover, so far
    const PanelPixels pixels(draw_data);
    uint32_t list_first_index = 0;
    for (int l = 0; l < draw_data.CmdListsCount; ++l) {
        const ImDrawList& list = *draw_data.CmdLists[l];
        for (const ImDrawCmd& command : list.CmdBuffer) {
            const std::optional<VkRect2D> clip = clip_rect(command, pixels, extent);
            if (!clip)
                continue; // the renderer does not draw it
            const ImDrawVert* vertices = list.VtxBuffer.Data + command.VtxOffset;
            const ImDrawIdx* indices = list.IdxBuffer.Data + command.IdxOffset;
            for (uint32_t i = 0; i + 3 <= command.ElemCount;) {
                if (i + 6 <= command.ElemCount) {
                    const std::optional<PixelBox> box = opaque_rectangle(vertices, indices + i, pixels, white_uv);
                    if (box && (box->x1 - box->x0) * (box->y1 - box->y0) >= float(MIN_CLEARED_PIXELS) &&
                        std::none_of(drawn.begin(), drawn.end(),
                                     [&](const PixelBox& other) { return other.overlaps(*box); })) {
                        plan.cleared_indices.push_back(list_first_index + command.IdxOffset + i);
                        const PixelBox visible = intersection(*box, *clip);
                        if (visible.x0 < visible.x1 && visible.y0 < visible.y1)
                            plan.clears.push_back(
                                {{{int32_t(visible.x0), int32_t(visible.y0)},
                                  {uint32_t(visible.x1 - visible.x0), uint32_t(visible.y1 - visible.y0)}},
                                 linear_colour(vertices[indices[i]].col)});
                        i += 6;
                        continue;
                    }
                }
                const PixelBox visible = intersection(triangle_box(vertices, indices + i, pixels), *clip);
                if (visible.x0 < visible.x1 && visible.y0 < visible.y1)
                    drawn.push_back(visible);
                i += 3;
            }
        }
        list_first_index += uint32_t(list.IdxBuffer.Size);
    }
    return plan;
}

} // namespace app
