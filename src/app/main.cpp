#include <malloc.h>

#include "app/cli.h"
#include "base/huge_pages.h"

int main(int argc, char** argv) {
    base::reexec_with_huge_pages(argv); // returns only when it has nothing to do
    // Decoded images and their mip chains (megabytes each) are freed as soon as they are uploaded.
    // glibc's default threshold rises after the first such free, after which big blocks come from
    // heap arenas that keep freed pages; a fixed threshold keeps them in mappings that go back
    // to the system at once, so they do not add to the peak memory of the upload that follows.
    mallopt(M_MMAP_THRESHOLD, 1 << 20);
    // Fixing that threshold also stops glibc from raising its trim threshold with it, which then
    // stays at 128 KiB: every frame, lavapipe's freed scene memory went back to the system and
    // was faulted in again (100 helmet frames at 1280x720 with 4 KiB pages: 6.6 s, against 3.9 s
    // with this; base/huge_pages.h's single heap has the same effect where it applies).
    mallopt(M_TRIM_THRESHOLD, 32 << 20);
    return app::run(argc, argv);
}
