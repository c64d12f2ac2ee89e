// SIGINT/SIGTERM under base::DeferStop are recorded, not acted on, until the code asks.
#include <csignal>
#include <future>

#include <gtest/gtest.h>

#include "base/stop_signal.h"

namespace {

TEST(StopSignal, DeferredSignalIsTakenByThrowIfStopped) {
    base::install_signal_handlers();
    base::DeferStop defer;
    base::throw_if_stopped(); // nothing pending: no throw
    for (int signal : {SIGTERM, SIGINT}) {
        std::raise(signal);
        EXPECT_EQ(base::pending_stop_signal(), signal);
        try {
            base::throw_if_stopped(" after 3 of 10 frames");
            FAIL() << "no Stopped";
        } catch (const base::Stopped& e) {
            EXPECT_EQ(e.signal(), signal);
            EXPECT_EQ(std::string(e.what()), std::string("stopped by ") +
                                                 (signal == SIGINT ? "SIGINT" : "SIGTERM") +
                                                 " after 3 of 10 frames");
        }
        EXPECT_EQ(base::pending_stop_signal(), 0);
    }
}

// The viewer's wake-up: a thread in wait_for_stop_signal returns for a signal, whether it came
// before or during the wait, and for release_stop_signal_wait; posts of signals already taken
// (the test above) wake no one.
TEST(StopSignal, WaitReturnsForASignalOrARelease) {
    base::install_signal_handlers();
    base::DeferStop defer;
    std::future<bool> signalled = std::async(std::launch::async, base::wait_for_stop_signal);
    std::raise(SIGTERM);
    EXPECT_TRUE(signalled.get());
    EXPECT_THROW(base::throw_if_stopped(), base::Stopped);
    std::future<bool> released = std::async(std::launch::async, base::wait_for_stop_signal);
    base::release_stop_signal_wait();
    EXPECT_FALSE(released.get());
}

// Without anyone deferring, the signal keeps its default action: the process ends by it.
TEST(StopSignalDeathTest, UndeferredSignalEndsTheProcess) {
    EXPECT_EXIT(
        {
            base::install_signal_handlers();
            std::raise(SIGTERM);
        },
        testing::KilledBySignal(SIGTERM), "");
    EXPECT_EXIT(
        {
            base::install_signal_handlers();
            {
                base::DeferStop defer;
                std::raise(SIGTERM);
            } // pending when the last DeferStop goes
            std::_Exit(0);
        },
        testing::KilledBySignal(SIGTERM), "");
}

} // namespace
