#include "app/option_values.h"

#include <optional>
#include <utility>

#include "base/decimal.h"
#include "base/input_error.h"

namespace app {
namespace {

// Vulkan's guaranteed maxImageDimension2D is 4096; 16384 is common.
constexpr uint32_t MAX_TARGET_SIZE = 16384;

constexpr std::pair<const char*, scene::DebugView> DEBUG_VIEWS[] = {
    {"normals", scene::DebugView::Normals},   {"tangents", scene::DebugView::Tangents},
    {"uv", scene::DebugView::Uv},             {"diffuse", scene::DebugView::Diffuse},
    {"specular", scene::DebugView::Specular}, {"lighting", scene::DebugView::Lighting},
    {"shadow", scene::DebugView::Shadow}};

} // namespace

scene::DebugView parse_debug_view(const std::string& name) {
    for (const auto& [view_name, view] : DEBUG_VIEWS) {
        if (name == view_name)
            return view;
    }
    throw base::InputError("--debug: unknown view '" + name +
                           "' (expected normals, tangents, uv, diffuse, specular, lighting or shadow)");
}

std::string debug_view_names() {
    std::string names;
    for (const auto& [view_name, view] : DEBUG_VIEWS)
        names += (names.empty() ? "{" : ",") + std::string(view_name);
    return names + "}";
}

void check_shadow_choice(const std::string& choice) {
    if (choice != "on" && choice != "off")
        scene::parse_light_kinds(choice, "--shadows");
}

VkExtent2D parse_size(const std::string& text) {
    const std::optional<std::pair<uint32_t, uint32_t>> size = base::parse_digit_pair(text, 'x', 6);
    if (!size)
        throw base::InputError("--size: expected WxH such as 1280x720, got '" + text + "'");
    const auto [width, height] = *size;
    if (width == 0 || height == 0 || width > MAX_TARGET_SIZE || height > MAX_TARGET_SIZE)
        throw base::InputError("--size: " + text + " is out of range (1x1 to " +
                               std::to_string(MAX_TARGET_SIZE) + "x" + std::to_string(MAX_TARGET_SIZE) + ")");
    return {width, height};
}

} // namespace app
