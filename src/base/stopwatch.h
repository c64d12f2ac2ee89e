// base::Stopwatch: wall-clock time since a start (steady clock), for the stage timings of `-v`,
// `bench` and the reports.
#pragma once
#include <chrono>

namespace base {

class Stopwatch {
public:
    double ms() const { return std::chrono::duration<double, std::milli>(Clock::now() - start_).count(); }
    double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
    // The milliseconds since the start, which then moves to now: one stage after another.
    double lap_ms() {
        const Clock::time_point now = Clock::now();
        const double ms = std::chrono::duration<double, std::milli>(now - start_).count();
        start_ = now;
        return ms;
    }

private:
    using Clock = std::chrono::steady_clock;
    Clock::time_point start_ = Clock::now();
};

} // namespace base
