// The soak tests' hook (tools/soak.sh, tests/cmake/soak.cmake): with VKPHONG_MEMORY_REPORT=1 in the
// environment, render and view print the process's memory after every frame on stderr.
#pragma once
#include <cstdint>

#include <cstdint>

namespace app {

// VmRSS and VmHWM of /proc/self/status, in KiB (0 where the file lacks them).
struct ProcessMemory {
    uint64_t rss_kib = 0;
    uint64_t peak_kib = 0;
};
ProcessMemory process_memory();

// When VKPHONG_MEMORY_REPORT=1: prints "memory: frame N rss_kib R peak_kib P" (VmRSS and VmHWM of
// /proc/self/status) on stderr. `frame` counts frames done, from 1.
void report_memory(uint32_t frame);

} // namespace app
