#include "app/viewer_hooks.h"

#include <algorithm>

#include "base/decimal.h"

namespace app {

namespace {

constexpr size_t FRAME_DIGITS = 9;
constexpr size_t SIDE_DIGITS = 5;

} // namespace

std::optional<ResizeHook> parse_resize_hook(std::string_view text) {
    const size_t colon = text.find(':');
    if (colon == std::string_view::npos)
        return std::nullopt;
    const std::optional<uint32_t> frame = base::parse_digits(text.substr(0, colon), FRAME_DIGITS);
    const auto size = base::parse_digit_pair(text.substr(colon + 1), 'x', SIDE_DIGITS);
    if (!frame || !size || size->first == 0 || size->second == 0)
        return std::nullopt;
    return ResizeHook{*frame, size->first, size->second};
}

std::optional<PathHook> parse_path_hook(std::string_view text) {
    const size_t colon = text.find(':');
    if (colon == std::string_view::npos || colon + 1 == text.size())
        return std::nullopt;
    const std::optional<uint32_t> frame = base::parse_digits(text.substr(0, colon), FRAME_DIGITS);
    if (!frame)
        return std::nullopt;
    return PathHook{*frame, std::string(text.substr(colon + 1))};
}

uint32_t frame_hooks_end(const ViewOptions& options) {
    if (options.cycle_every)
        return UINT32_MAX;
    uint32_t end = options.frames.value_or(0);
    auto after = [&end](uint32_t frame) { end = std::max(end, frame); };
    for (const ResizeHook& hook : options.resize_at)
        after(hook.frame);
    for (const std::vector<PathHook>* hooks : {&options.drop_at, &options.save_scene_at}) {
        for (const PathHook& hook : *hooks)
            after(hook.frame);
    }
    for (std::optional<uint32_t> frame : {options.reload_shaders_at, options.iconify_at})
        after(frame.value_or(0));
    if (options.panel_edits_at)
        after(*options.panel_edits_at + 1); // applied while drawing the frame after that many
    return end;
}

std::vector<TimedKey> timed_keys(const std::vector<std::string>& hooks) {
    std::vector<TimedKey> keys;
    for (const std::string& hook : hooks) {
        size_t colon = hook.find(':');
        TimedKey key{std::stod(hook.substr(0, colon)), hook.substr(colon + 1), {}};
        key.key = parse_key_name(key.name).value();
        keys.push_back(key);
    }
    std::stable_sort(keys.begin(), keys.end(), [](const TimedKey& a, const TimedKey& b) { return a.at < b.at; });
    return keys;
}

} // namespace app
