#include "base/heap.h"

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <string_view>

#include <malloc.h>
#include <sys/mman.h>

namespace base {

namespace {

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer) || __has_feature(thread_sanitizer)
#define VKPHONG_SANITIZER_ALLOCATOR 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define VKPHONG_SANITIZER_ALLOCATOR 1
#endif

#if defined(VKPHONG_SANITIZER_ALLOCATOR)
constexpr bool allocator_is_glibc = false;
#elif defined(__GLIBC__)
constexpr bool allocator_is_glibc = true;
#else
constexpr bool allocator_is_glibc = false;
#endif

// The kernel's THP mode, the bracketed word of "always [madvise] never"; empty without THP. Read
// once: it does not change while the program runs, and buffers ask for it often.
const std::string& kernel_thp_mode() {
    static const std::string mode = [] {
        std::ifstream file("/sys/kernel/mm/transparent_hugepage/enabled");
        std::string line;
        std::getline(file, line);
        const size_t open = line.find('[');
        const size_t close = line.find(']', open);
        if (open == std::string::npos || close == std::string::npos)
            return std::string();
        return line.substr(open + 1, close - open - 1);
    }();
    return mode;
}

bool huge_pages_on_request() {
    const std::string& mode = kernel_thp_mode();
    return mode == "madvise" || mode == "always";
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

// Where the arena count comes from: the user's environment wins over vkphong's default of one.
struct ArenaSetting {
    std::string count;
    std::string source;
};

ArenaSetting arena_setting() {
    if (std::optional<std::string> tunable = tunable_value("glibc.malloc.arena_max"))
        return {*tunable, "glibc.malloc.arena_max"};
    if (const char* variable = std::getenv("MALLOC_ARENA_MAX"))
        return {variable, "MALLOC_ARENA_MAX"};
    return {"1", "vkphong"};
}

} // namespace

void configure_heap() {
    if constexpr (allocator_is_glibc) {
        if (arena_setting().source == "vkphong")
            mallopt(M_ARENA_MAX, 1);
        // Decoded images and their mip chains (megabytes each) are freed as soon as they are
        // uploaded. glibc's default threshold rises after the first such free, after which big
        // blocks come from heap arenas that keep freed pages; a fixed threshold keeps them in
        // mappings that go back to the system at once, so they do not add to the peak memory of
        // the upload that follows.
        mallopt(M_MMAP_THRESHOLD, 1 << 20);
        // Fixing that threshold also stops glibc from raising its trim threshold with it, which
        // then stays at 128 KiB: every frame, lavapipe's freed scene memory would go back to the
        // system and be faulted in again (100 helmet frames at 1280x720: 6.6 s against 3.9 s).
        mallopt(M_TRIM_THRESHOLD, 32 << 20);
    }
}

void advise_huge_pages(void* data, size_t size) {
    if (size < HUGE_PAGE_BYTES || !huge_pages_on_request())
        return;
    const uintptr_t begin =
        (reinterpret_cast<uintptr_t>(data) + HUGE_PAGE_BYTES - 1) & ~(HUGE_PAGE_BYTES - 1);
    const uintptr_t end = (reinterpret_cast<uintptr_t>(data) + size) & ~(HUGE_PAGE_BYTES - 1);
    if (begin < end)
        madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

std::string heap_pages_setting() {
    const std::string& mode = kernel_thp_mode();
    std::string line = "kernel transparent huge pages " + (mode.empty() ? "unavailable" : "[" + mode + "]");
    line += ", glibc.malloc.hugetlb=" + tunable_value("glibc.malloc.hugetlb").value_or("unset");
    if (!allocator_is_glibc)
        return line + " (not glibc's allocator)";
    const ArenaSetting arenas = arena_setting();
    line += ", arenas " + arenas.count + " (" + arenas.source + ")";
    if (huge_pages_on_request())
        line += ", large buffers MADV_HUGEPAGE";
    return line;
}

} // namespace base
