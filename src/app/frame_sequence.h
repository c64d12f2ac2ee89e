// The frame loop `render` and `batch` share: draw each frame of a sequence, read it back, write it.
#pragma once
#include <functional>

#include "app/frame_output.h"
#include "app/headless.h"
#include "app/progress.h"
#include "app/scene_options.h"
#include "app/shard.h"

namespace app {

// Frames [range.begin, range.end) of the sequence `options` describes (frame i at --time + i / fps),
// drawn in `session` and written to `output`, with a "wrote PATH" line per file when `announce`.
// SIGINT/SIGTERM stop it after the current frame's file (base::Stopped). `first_frame_done` is
// called once the first frame's file is written (render's stage log times it apart).
void render_frames(HeadlessSession& session, const SceneOptions& options, ItemRange range, FrameOutput& output,
                   Progress& progress, bool announce, const std::function<void()>& first_frame_done = {});

} // namespace app
