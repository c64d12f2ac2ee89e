// CPU time as milliseconds, for the stage and upload timings of `bench` and `-v`.
#pragma once
#include <time.h>

namespace base {

// CLOCK_PROCESS_CPUTIME_ID (all threads) or CLOCK_THREAD_CPUTIME_ID (the caller's).
inline double cpu_ms(clockid_t clock) {
    timespec time{};
    clock_gettime(clock, &time);
    return double(time.tv_sec) * 1e3 + double(time.tv_nsec) / 1e6;
}

} // namespace base
