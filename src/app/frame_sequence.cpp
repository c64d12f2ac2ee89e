#include "app/frame_sequence.h"

#include <condition_variable>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

#include "app/memory_report.h"
#include "base/stop_signal.h"
#include "base/stopwatch.h"

namespace app {
namespace {

// Writes frames on a thread of its own, in order, while the caller draws the next one: one frame at
// a time is with the writer, so a sequence holds two frames' pixels whatever its length. A write's
// error (base::InputError, base::Stopped while waiting for a FIFO's reader) is rethrown by the
// caller's next write() or wait().
class FrameWriter {
public:
    FrameWriter(FrameOutput& output, bool announce)
        : output_(output), announce_(announce), thread_([this] { run(); }) {}
    // Lets the write in progress finish (its file is then whole), dropping its error: the caller is
    // already leaving by another.
    ~FrameWriter() {
        {
            std::lock_guard lock(mutex_);
            quit_ = true;
        }
        changed_.notify_all();
        thread_.join();
    }
    FrameWriter(const FrameWriter&) = delete;
    FrameWriter& operator=(const FrameWriter&) = delete;

    // Hands frame `index` over once the frame before it is written; `frame` gets the writer's
    // previous buffer back (same size: nothing is allocated or copied).
    void write(uint32_t index, image::Rgba8Image& frame) {
        wait();
        {
            std::lock_guard lock(mutex_);
            std::swap(frame_, frame);
            index_ = index;
            pending_ = true;
        }
        changed_.notify_all();
    }
    // Until the frame handed over last is written.
    void wait() {
        const base::Stopwatch watch;
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [this] { return !pending_; });
        wait_ms_ += watch.ms();
        if (error_)
            std::rethrow_exception(std::exchange(error_, nullptr));
    }
    // The time spent encoding and writing, and the caller's time waiting for it (after wait()).
    double write_ms() const { return write_ms_; }
    double wait_ms() const { return wait_ms_; }

private:
    void run() {
        std::unique_lock lock(mutex_);
        for (;;) {
            changed_.wait(lock, [this] { return pending_ || quit_; });
            if (!pending_)
                return;
            lock.unlock(); // frame_ and index_ are the writer's until pending_ is cleared
            const base::Stopwatch watch;
            std::exception_ptr error;
            try {
                base::FileBeingWritten writing; // its "wrote" line too, before a long frame may be cut
                output_.write(index_, frame_, announce_);
            } catch (...) {
                error = std::current_exception();
            }
            lock.lock();
            write_ms_ += watch.ms();
            error_ = error;
            pending_ = false;
            changed_.notify_all();
        }
    }

    FrameOutput& output_;
    const bool announce_;
    std::mutex mutex_;
    std::condition_variable changed_;
    image::Rgba8Image frame_;
    uint32_t index_ = 0;
    bool pending_ = false;
    bool quit_ = false;
    std::exception_ptr error_;
    double write_ms_ = 0;
    double wait_ms_ = 0;
    std::thread thread_; // last: it starts on a complete object
};

} // namespace

void render_frames(HeadlessSession& session, const SceneOptions& options, ItemRange range, FrameOutput& output,
                   Progress& progress, bool announce, const std::function<void()>& first_frame_done,
                   FrameTimes* times) {
    image::Rgba8Image frame;
    FrameTimes unused;
    FrameTimes& sum = times ? *times : unused;
    FrameWriter writer(output, announce);
    for (uint64_t i = range.begin; i < range.end; ++i) {
        const auto index = static_cast<uint32_t>(i);
        base::Stopwatch watch;
        session.draw(options.time + index / options.fps, true); // while the frame before is written
        sum.draw_ms += watch.lap_ms();
        if (times) // a query read: only when asked
            times->gpu_ms += session.offscreen().last_gpu_ms().value_or(0.0);
        session.read_pixels(frame);
        sum.readback_ms += watch.lap_ms();
        writer.write(index, frame);
        ++sum.frames;
        progress.frame_done();
        const auto done = static_cast<uint32_t>(i + 1 - range.begin);
        report_memory(done);
        const bool stopping = base::pending_stop_signal() != 0;
        if ((done == 1 && first_frame_done) || stopping)
            writer.wait(); // the file is written, as the stage log and a stop report it
        if (done == 1 && first_frame_done)
            first_frame_done();
        if (stopping)
            progress.finish(); // the error line goes below the progress line
        base::throw_if_stopped(" after " + std::to_string(done) + " of " +
                               std::to_string(range.end - range.begin) + " frames");
    }
    writer.wait();
    sum.encode_write_ms += writer.write_ms();
    sum.write_wait_ms += writer.wait_ms();
}

} // namespace app
