// The viewer's automation hooks as the command line gives them (app/viewer.h, ViewOptions): which
// frame each counts to, and the keys --key-at types. The viewer (app/viewer.cpp) applies them.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/viewer.h"
#include "app/viewer_input.h"

namespace app {

// The command line's FRAME:WxH (--resize-at) and FRAME:PATH (--drop-at, --save-scene-at): FRAME
// and the sides in digits only, sides above 0, a path not empty; nullopt for anything else.
std::optional<ResizeHook> parse_resize_hook(std::string_view text);
std::optional<PathHook> parse_path_hook(std::string_view text);

// The presented-frame count before which frame-counted hooks (--frames, --resize-at, ...) are still
// to come; until then the viewer draws every frame, as those hooks count frames. 0 for none,
// UINT32_MAX with --cycle-every, which never ends.
uint32_t frame_hooks_end(const ViewOptions& options);

// A --key-at hook: KEY typed SECONDS after the first frame was presented.
struct TimedKey {
    double at = 0;
    std::string name;
    KeyPress key;
};
// The --key-at hooks (SECONDS:KEY, as the command line checked them), in time order.
std::vector<TimedKey> timed_keys(const std::vector<std::string>& hooks);

} // namespace app
