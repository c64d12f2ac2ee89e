#include "base/stop_signal.h"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>

namespace base {
namespace {

volatile std::sig_atomic_t pending_signal = 0;
std::atomic<int> defer_depth{0}; // lock-free, so the handler may read it
static_assert(std::atomic<int>::is_always_lock_free);
int frame_cutters = 0;  // StopCutsLongFrames alive (main thread only)
int files_written = 0;  // FileBeingWritten alive (main thread only)
std::optional<std::chrono::steady_clock::time_point> stop_seen; // by end_if_stop_overdue

constexpr std::chrono::seconds FRAME_GRACE{1};

const char* signal_name(int signal) {
    return signal == SIGINT ? "SIGINT" : "SIGTERM";
}

void take_default_action(int signal) {
    std::signal(signal, SIG_DFL);
    std::raise(signal);
}

extern "C" void on_stop_signal(int signal) {
    pending_signal = signal;
    if (defer_depth.load() == 0)
        take_default_action(signal);
}

} // namespace

void install_signal_handlers() {
    for (int signal : {SIGINT, SIGTERM}) {
        struct sigaction old {};
        sigaction(signal, nullptr, &old);
        if (old.sa_handler == SIG_IGN)
            continue;
        struct sigaction action {};
        action.sa_handler = on_stop_signal;
        sigemptyset(&action.sa_mask);
        action.sa_flags = SA_RESTART; // the driver's threads and their system calls never see EINTR
        sigaction(signal, &action, nullptr);
    }
    std::signal(SIGPIPE, SIG_IGN);
}

DeferStop::DeferStop() {
    ++defer_depth;
}

DeferStop::~DeferStop() {
    if (--defer_depth == 0 && pending_signal != 0)
        take_default_action(pending_signal);
}

StopCutsLongFrames::StopCutsLongFrames() {
    ++frame_cutters;
}

StopCutsLongFrames::~StopCutsLongFrames() {
    --frame_cutters;
}

FileBeingWritten::FileBeingWritten() {
    ++files_written;
}

FileBeingWritten::~FileBeingWritten() {
    --files_written;
}

void end_if_stop_overdue() {
    int signal = pending_signal;
    if (signal == 0 || frame_cutters == 0 || files_written != 0) {
        stop_seen.reset();
        return;
    }
    auto now = std::chrono::steady_clock::now();
    if (!stop_seen)
        stop_seen = now;
    if (now - *stop_seen < FRAME_GRACE)
        return;
    // The driver's threads are still drawing, so nothing is torn down: the kernel frees it all.
    std::cout.flush();
    std::fprintf(stderr, "error: stopped by %s while drawing a frame (not finished %lld s after the signal)\n",
                 signal_name(signal), static_cast<long long>(FRAME_GRACE.count()));
    std::_Exit(128 + signal);
}

int pending_stop_signal() {
    return pending_signal;
}

void throw_if_stopped(const std::string& context) {
    int signal = pending_signal;
    if (signal == 0)
        return;
    pending_signal = 0;
    throw Stopped(signal, std::string("stopped by ") + signal_name(signal) + context);
}

} // namespace base
