// Transparent huge pages for the heap (issue 19). Start-up touches about 250 MB of new memory: the
// decoded images, their mip chains, the decoder's own buffers and the driver's copies of them
// (lavapipe's device memory is ordinary process memory). At 4 KiB a page that is some 60 000 page
// faults, which on a virtual machine like CI's cost more than the copies themselves (the helmet's
// buffer-to-image copies: 260 ms of CPU with 4 KiB pages, 26 ms with 2 MiB ones). Where the kernel
// gives huge pages only to memory that asks for them (THP mode "madvise", Debian's default),
// glibc asks for them when its tunable glibc.malloc.hugetlb=1 is set; glibc reads tunables only
// when a process starts, so main re-executes the program once with it set, and with
// glibc.malloc.arena_max=1, so that every thread allocates from that one huge-page heap.
#pragma once
#include <string>

namespace base {

// Re-executes this program (same process, arguments and environment, plus glibc.malloc.hugetlb=1
// and glibc.malloc.arena_max=1 in GLIBC_TUNABLES) when the kernel's mode is "madvise" and
// GLIBC_TUNABLES does not already set glibc.malloc.hugetlb; a value the user set for either is
// kept. Returns when there is nothing to do (another THP mode, a sanitizer build whose allocator
// is not glibc's, not Linux with glibc) or the exec failed; the program then runs on with 4 KiB
// pages. Call first in main, before any thread starts.
void reexec_with_huge_pages(char** argv);

// How this process's heap gets its pages, for -v and bench: "kernel transparent huge pages
// [madvise], glibc.malloc.hugetlb=1, glibc.malloc.arena_max=1" (the kernel's mode, then each
// tunable's value or "unset").
std::string heap_pages_setting();

} // namespace base
