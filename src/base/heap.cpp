#include "base/huge_pages.h"

#include <cstdlib>
#include <fstream>
#include <optional>
#include <string_view>

#include <unistd.h>

namespace base {

namespace {

constexpr std::string_view huge_pages_tunable = "glibc.malloc.hugetlb";
// One heap for every thread: with per-thread arenas, the device thread (LLVM's start-up), the
// decoders and lavapipe's threads each grow a heap of their own in fresh memory (the helmet's
// start to PNG: 0.55 s with them, 0.43 s with one arena, on this project's CI machine).
constexpr std::string_view arenas_tunable = "glibc.malloc.arena_max";

#if defined(__SANITIZE_ADDRESS__)
constexpr bool allocator_is_glibc = false;
#elif defined(__GLIBC__)
constexpr bool allocator_is_glibc = true;
#else
constexpr bool allocator_is_glibc = false;
#endif

// The kernel's THP mode, the bracketed word of "always [madvise] never"; empty without THP.
std::string kernel_thp_mode() {
    std::ifstream file("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string line;
    std::getline(file, line);
    const size_t open = line.find('[');
    const size_t close = line.find(']', open);
    if (open == std::string::npos || close == std::string::npos)
        return {};
    return line.substr(open + 1, close - open - 1);
}

// The value GLIBC_TUNABLES ("name=value:name=value") gives a tunable, if it names it.
std::optional<std::string> tunable_value(std::string_view tunable) {
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    if (tunables == nullptr)
        return std::nullopt;
    std::string_view rest = tunables;
    while (!rest.empty()) {
        const size_t colon = rest.find(':');
        const std::string_view entry = rest.substr(0, colon);
        if (entry.size() > tunable.size() && entry.substr(0, tunable.size()) == tunable &&
            entry[tunable.size()] == '=')
            return std::string(entry.substr(tunable.size() + 1));
        rest = colon == std::string_view::npos ? std::string_view() : rest.substr(colon + 1);
    }
    return std::nullopt;
}

} // namespace

void reexec_with_huge_pages(char** argv) {
    if (!allocator_is_glibc || kernel_thp_mode() != "madvise" || tunable_value(huge_pages_tunable))
        return;
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    std::string value = std::string(huge_pages_tunable) + "=1";
    if (!tunable_value(arenas_tunable))
        value += ":" + std::string(arenas_tunable) + "=1";
    if (tunables != nullptr && *tunables != '\0')
        value = std::string(tunables) + ":" + value;
    if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0)
        return;
    execv("/proc/self/exe", argv);
    // Only reached when the exec failed: run on as we are, without the variable we set.
    if (tunables != nullptr)
        setenv("GLIBC_TUNABLES", tunables, 1);
    else
        unsetenv("GLIBC_TUNABLES");
}

std::string heap_pages_setting() {
    const std::string mode = kernel_thp_mode();
    std::string line = "kernel transparent huge pages " + (mode.empty() ? "unavailable" : "[" + mode + "]");
    for (std::string_view tunable : {huge_pages_tunable, arenas_tunable})
        line += ", " + std::string(tunable) + "=" + tunable_value(tunable).value_or("unset");
    if (!allocator_is_glibc)
        line += " (not glibc's allocator)";
    return line;
}

} // namespace base
