#include "app/memory_report.h"

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <string_view>

namespace app {
namespace {

bool memory_report_enabled() {
    static const bool enabled = [] {
        const char* value = std::getenv("VKPHONG_MEMORY_REPORT");
        return value != nullptr && std::string_view(value) == "1";
    }();
    return enabled;
}

} // namespace

ProcessMemory process_memory() {
    ProcessMemory memory;
    std::ifstream status("/proc/self/status");
    std::string key;
    for (std::string value; status >> key >> value;) {
        if (key == "VmRSS:")
            memory.rss_kib = std::stoull(value); // the kernel reports both in kB (KiB)
        else if (key == "VmHWM:")
            memory.peak_kib = std::stoull(value);
        status.ignore(256, '\n');
    }
    return memory;
}

void report_memory(uint32_t frame) {
    if (!memory_report_enabled())
        return;
    ProcessMemory memory = process_memory();
    std::cerr << "memory: frame " << frame << " rss_kib " << memory.rss_kib << " peak_kib " << memory.peak_kib << "\n";
}

} // namespace app
