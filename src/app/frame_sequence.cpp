#include "app/frame_sequence.h"

#include <string>

#include "app/memory_report.h"
#include "base/stop_signal.h"
#include "base/stopwatch.h"

namespace app {

void render_frames(HeadlessSession& session, const SceneOptions& options, ItemRange range, FrameOutput& output,
                   Progress& progress, bool announce, const std::function<void()>& first_frame_done,
                   FrameTimes* times) {
    image::Rgba8Image frame;
    FrameTimes unused;
    FrameTimes& sum = times ? *times : unused;
    for (uint64_t i = range.begin; i < range.end; ++i) {
        const auto index = static_cast<uint32_t>(i);
        base::Stopwatch watch;
        session.draw(options.time + index / options.fps, true);
        sum.draw_ms += watch.lap_ms();
        if (times) // a query read: only when asked
            times->gpu_ms += session.offscreen().last_gpu_ms().value_or(0.0);
        session.read_pixels(frame);
        sum.readback_ms += watch.lap_ms();
        output.write(index, frame, announce);
        sum.encode_write_ms += watch.lap_ms();
        ++sum.frames;
        progress.frame_done();
        const auto done = static_cast<uint32_t>(i + 1 - range.begin);
        report_memory(done);
        if (done == 1 && first_frame_done)
            first_frame_done();
        if (base::pending_stop_signal() != 0)
            progress.finish(); // the error line goes below the progress line
        base::throw_if_stopped(" after " + std::to_string(done) + " of " +
                               std::to_string(range.end - range.begin) + " frames");
    }
}

} // namespace app
