#include "base/stop_signal.h"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>

#include <semaphore.h>

namespace base {
namespace {

volatile std::sig_atomic_t pending_signal = 0;
std::atomic<int> defer_depth{0}; // lock-free, so the handler may read it
static_assert(std::atomic<int>::is_always_lock_free);
std::atomic<int> frame_cutters{0}; // StopCutsLongFrames alive
std::atomic<int> files_written{0}; // FileBeingWritten alive, on any thread (batch writes on one of its own)
std::optional<std::chrono::steady_clock::time_point> stop_seen; // by end_if_stop_overdue

constexpr std::chrono::seconds FRAME_GRACE{1};

const char* signal_name(int signal) {
    return signal == SIGINT ? "SIGINT" : "SIGTERM";
}

// Posted by the handler (sem_post is async-signal-safe) for wait_for_stop_signal; made before main.
struct WakeSemaphore {
    sem_t sem;
    WakeSemaphore() { sem_init(&sem, 0, 0); }
} wake;
std::atomic<bool> wait_released{false};

void take_default_action(int signal) {
    std::signal(signal, SIG_DFL);
    std::raise(signal);
}

extern "C" void on_stop_signal(int signal) {
    pending_signal = signal;
    if (defer_depth.load() == 0)
        take_default_action(signal);
    const int saved_errno = errno; // the interrupted code may be reading it
    sem_post(&wake.sem);
    errno = saved_errno;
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

bool wait_for_stop_signal() {
    for (;;) {
        if (sem_wait(&wake.sem) != 0)
            continue; // EINTR
        if (wait_released.exchange(false))
            return false;
        if (pending_signal != 0)
            return true; // else a post left by a signal already taken
    }
}

void release_stop_signal_wait() {
    wait_released = true;
    sem_post(&wake.sem);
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
