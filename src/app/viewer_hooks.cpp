#include "app/viewer_hooks.h"

#include <algorithm>
#include <cstdio>

namespace app {

std::optional<std::string> hook_path(const std::string& hook, uint32_t presented) {
    size_t colon = hook.find(':');
    if (colon == std::string::npos || std::to_string(presented) != hook.substr(0, colon))
        return std::nullopt;
    return hook.substr(colon + 1);
}

uint32_t frame_hooks_end(const ViewOptions& options) {
    if (options.cycle_every)
        return UINT32_MAX;
    uint32_t end = options.frames.value_or(0);
    auto after = [&end](uint32_t frame) { end = std::max(end, frame); };
    for (const std::vector<std::string>* hooks : {&options.resize_at, &options.drop_at, &options.save_scene_at}) {
        for (const std::string& hook : *hooks) {
            uint32_t frame = 0;
            if (std::sscanf(hook.c_str(), "%u:", &frame) == 1)
                after(frame);
        }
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
