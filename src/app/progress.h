// The progress line of a long `render --frames` or `batch`: done/total, frames per second and the
// time left, redrawn in place on stderr. Only on a terminal, and never with --quiet.
#pragma once
#include <cstdint>

#include "base/stopwatch.h"

namespace app {

class Progress {
public:
    // Active when `enabled`, stderr is a terminal and there is more than one frame.
    Progress(uint64_t total_frames, bool enabled);
    bool active() const { return active_; }
    // One more frame done: redraws the line.
    void frame_done();
    // Clears the line so that a message can be printed; the next frame_done draws it again.
    void clear();
    // Ends the line (a newline after the last state).
    void finish();

private:
    bool active_;
    uint64_t total_;
    uint64_t done_ = 0;
    base::Stopwatch watch_;
};

} // namespace app
