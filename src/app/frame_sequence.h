// The frame loop `render` and `batch` share: draw each frame of a sequence, read it back, write it
// (on a thread of its own while the next frame is drawn).
#pragma once
#include <functional>

#include "app/frame_output.h"
#include "app/headless.h"
#include "app/progress.h"
#include "app/scene_options.h"
#include "app/shard.h"

namespace app {

// Where the frames' time went, summed over them (batch --json reports it per job).
struct FrameTimes {
    uint32_t frames = 0;
    double draw_ms = 0;         // recording, submitting and waiting for each frame, its GPU time inside
    double gpu_ms = 0;          // GPU time (timestamps): the render and the copy into the host buffer
    double readback_ms = 0;     // copying the pixels out of that buffer
    double encode_write_ms = 0; // the PNG encode and the file's write, or the raw stream's write
    double write_wait_ms = 0;   // waiting for those (on their own thread, beside the next frame's draw)
};

// Frames [range.begin, range.end) of the sequence `options` describes (frame i at --time + i / fps),
// drawn in `session` and written to `output`, with a "wrote PATH" line per file when `announce`.
// SIGINT/SIGTERM stop it after the current frame's file (base::Stopped). `first_frame_done` is
// called once the first frame's file is written (render's stage log times it apart). With `times`,
// adds each frame's parts to it.
void render_frames(HeadlessSession& session, const SceneOptions& options, ItemRange range, FrameOutput& output,
                   Progress& progress, bool announce, const std::function<void()>& first_frame_done = {},
                   FrameTimes* times = nullptr);

} // namespace app
