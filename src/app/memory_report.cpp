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

void report_memory(uint32_t frame) {
    if (!memory_report_enabled())
        return;
    std::ifstream status("/proc/self/status");
    std::string key, rss = "?", peak = "?";
    for (std::string value; status >> key >> value;) {
        if (key == "VmRSS:")
            rss = value; // the kernel reports both in kB (KiB)
        else if (key == "VmHWM:")
            peak = value;
        status.ignore(256, '\n');
    }
    std::cerr << "memory: frame " << frame << " rss_kib " << rss << " peak_kib " << peak << "\n";
}

} // namespace app
