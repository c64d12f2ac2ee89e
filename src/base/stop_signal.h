// SIGINT and SIGTERM while a command has work it must finish (an output file, the frame of a
// sequence): the signal is held until that work is done, then either the command stops cleanly
// (exit 128 + signal, docs/command-line.md) or, where no code asks, the signal's default action.
#pragma once
#include <stdexcept>
#include <string>

namespace base {

// Installs the SIGINT and SIGTERM handlers (a signal the process inherited as ignored stays
// ignored, as nohup and background shells expect) and ignores SIGPIPE, so a pipe whose reader
// quit is a write error (EPIPE) to report instead of a silent death. Call once, early in main.
void install_signal_handlers();

// While at least one exists, SIGINT and SIGTERM are only recorded. When the last one goes and a
// signal is still pending, that signal takes its default action (the process ends by it).
class DeferStop {
public:
    DeferStop();
    ~DeferStop();
    DeferStop(const DeferStop&) = delete;
    DeferStop& operator=(const DeferStop&) = delete;
};

// While one exists, a frame the GPU is still drawing when SIGINT or SIGTERM comes gets a second to
// finish (end_if_stop_overdue); render and batch hold one, since an unfinished frame leaves them
// nothing to tidy. Without one (the viewer), the frame always finishes.
class StopCutsLongFrames {
public:
    StopCutsLongFrames();
    ~StopCutsLongFrames();
    StopCutsLongFrames(const StopCutsLongFrames&) = delete;
    StopCutsLongFrames& operator=(const StopCutsLongFrames&) = delete;
};

// Held by an output file while it is half written (a temporary file exists, or a device or FIFO
// has part of it): defers the stop as DeferStop does, and no frame is cut short meanwhile.
class FileBeingWritten {
public:
    FileBeingWritten();
    ~FileBeingWritten();
    FileBeingWritten(const FileBeingWritten&) = delete;
    FileBeingWritten& operator=(const FileBeingWritten&) = delete;

private:
    DeferStop defer_;
};

// Called between slices of a wait for the GPU to finish a frame. When a stop has been pending for a
// second, a StopCutsLongFrames exists and no FileBeingWritten does, ends the process with
// "error: stopped by SIGNAME while drawing a frame (not finished 1 s after the signal)" and exit
// 128 + signal (earlier output flushed first), so that one long frame does not hold a stop back.
void end_if_stop_overdue();

// Thrown to stop a command on a pending signal; the front end prints one "error:" line and exits
// 128 + signal.
class Stopped : public std::runtime_error {
public:
    Stopped(int signal, const std::string& message) : std::runtime_error(message), signal_(signal) {}
    int signal() const { return signal_; }

private:
    int signal_;
};

// The pending SIGINT or SIGTERM, or 0.
int pending_stop_signal();

// Blocks until SIGINT or SIGTERM arrives (true) or release_stop_signal_wait() is called (false): a
// thread of its own waits here to wake a loop that blocks where a signal does not interrupt it (the
// viewer waiting for window events). One waiting thread at a time.
bool wait_for_stop_signal();
void release_stop_signal_wait();

// When a signal is pending: takes it (it no longer ends the process) and throws Stopped with
// "stopped by SIGNAME" followed by `context` (e.g. " after 3 of 10 frames").
void throw_if_stopped(const std::string& context = "");

} // namespace base
