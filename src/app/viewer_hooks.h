// The viewer's automation hooks as the command line gives them (app/viewer.h, ViewOptions): which
// frame each counts to, and the keys --key-at types. The viewer (app/viewer.cpp) applies them.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/viewer.h"
#include "app/viewer_input.h"

namespace app {

// A FRAME:PATH hook's PATH when FRAME is `presented`.
std::optional<std::string> hook_path(const std::string& hook, uint32_t presented);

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
