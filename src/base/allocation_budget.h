// A bound on the bytes one thread may ask operator new for while a third-party decoder runs.
// Some decoders size their tables from counts in the data before reading the data those counts
// describe (libdraco's texture-coordinate orientations: a 32-bit count, filled bit by bit from a
// stream that has long run out). Their work follows their allocations, so capping the bytes they
// allocate at what the caller knows the result needs bounds the time too.
#pragma once
#include <cstdint>

namespace base {

// While one exists, every operator new and new[] on this thread counts against `bytes`; the
// request that would go past it throws std::bad_alloc instead (the nothrow forms return null). One at a time per thread. Frees are not credited back: this bounds the work done, not the memory held.
class AllocationBudget {
public:
    explicit AllocationBudget(uint64_t bytes);
    ~AllocationBudget();
    AllocationBudget(const AllocationBudget&) = delete;
    AllocationBudget& operator=(const AllocationBudget&) = delete;

    // The first refused request's size; 0 while none was refused.
    uint64_t refused_bytes() const;
};

} // namespace base
