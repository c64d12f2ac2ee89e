// How the heap gets its memory, set once at start-up without touching the environment.
//
// Start-up touches a few hundred megabytes of new memory: decoded images, their mip chains, the
// staging copies and lavapipe's device memory, which is process memory. Two settings matter:
// - one malloc arena for every thread (mallopt): with per-thread arenas, the device thread, the
//   decoders and lavapipe's threads each grow a heap of their own in fresh memory;
// - 2 MiB pages for the large buffers the program fills itself (decoded pixels, staging,
//   readback): where the kernel gives transparent huge pages only to memory that asks for them
//   (mode "madvise", Debian's default), they are advised with MADV_HUGEPAGE before first touch.
// glibc can also put its whole heap, lavapipe's allocations included, on huge pages, but only
// when GLIBC_TUNABLES=glibc.malloc.hugetlb=1 is in the environment at exec: that is the user's
// opt-in (docs/command-line.md, Environment), never set here.
#pragma once
#include <cstddef>
#include <string>

namespace base {

constexpr size_t HUGE_PAGE_BYTES = size_t(2) << 20; // x86-64's and arm64's transparent huge page

// Call first in main, before any thread starts: one arena (unless MALLOC_ARENA_MAX or
// glibc.malloc.arena_max says otherwise), a fixed mmap threshold and a trim threshold to go
// with it. A no-op where the allocator is not glibc's.
void configure_heap();

// Advises the whole huge pages inside [data, data + size) for transparent huge pages. Call
// before the memory is first written; errors (memory that is not anonymous, no THP) are ignored.
void advise_huge_pages(void* data, size_t size);

// How this process's heap gets its pages, for -v and bench, e.g. "kernel transparent huge pages
// [madvise], glibc.malloc.hugetlb=unset, arenas 1 (vkphong), large buffers MADV_HUGEPAGE".
std::string heap_pages_setting();

} // namespace base
