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
