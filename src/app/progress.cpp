#include "app/progress.h"

#include <cstdio>
#include <iostream>
#include <string>

#include <unistd.h>

namespace app {

Progress::Progress(uint64_t total_frames, bool enabled)
    : active_(enabled && total_frames > 1 && isatty(STDERR_FILENO)), total_(total_frames) {}

void Progress::frame_done() {
    ++done_;
    if (!active_)
        return;
    const double seconds = watch_.seconds();
    const double fps = seconds > 0 ? double(done_) / seconds : 0.0;
    const auto left = static_cast<uint64_t>(fps > 0 ? double(total_ - done_) / fps + 0.5 : 0.0);
    char line[96];
    std::snprintf(line, sizeof line, "\r%llu/%llu frames, %.1f fps, %llu:%02llu left\033[K",
                  static_cast<unsigned long long>(done_), static_cast<unsigned long long>(total_), fps,
                  static_cast<unsigned long long>(left / 60), static_cast<unsigned long long>(left % 60));
    std::cerr << line << std::flush;
}

void Progress::clear() {
    if (active_ && done_ > 0)
        std::cerr << "\r\033[K" << std::flush;
}

void Progress::finish() {
    if (active_ && done_ > 0)
        std::cerr << "\n";
}

} // namespace app
