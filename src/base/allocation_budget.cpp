#include "base/allocation_budget.h"

#include <cassert>
#include <cstddef>
#include <new>

#include <dlfcn.h>

#if defined(__clang__) && defined(__has_feature)
#if __has_feature(address_sanitizer)
#define VKPHONG_STATIC_ALLOCATOR_RUNTIME 1
#endif
#endif

namespace base {

namespace {

struct ThreadBudget {
    bool active = false;
    uint64_t left = 0;
    uint64_t refused = 0;
};

thread_local ThreadBudget budget;

} // namespace

AllocationBudget::AllocationBudget(uint64_t bytes) {
    assert(!budget.active);
    budget = {true, bytes, 0};
}

AllocationBudget::~AllocationBudget() { budget = {}; }

uint64_t AllocationBudget::refused_bytes() const { return budget.refused; }

#ifdef VKPHONG_STATIC_ALLOCATOR_RUNTIME
bool AllocationBudget::enforced() { return false; }
#else
bool AllocationBudget::enforced() { return true; }
#endif

} // namespace base

#ifndef VKPHONG_STATIC_ALLOCATOR_RUNTIME

namespace {

using AllocateFn = void* (*)(std::size_t);

// The operator new that this one replaces: the next definition after the executable's, which is
// libstdc++'s, or the sanitizer runtime's when one is loaded, so its deletes still match.
AllocateFn next_definition(const char* mangled_name) {
    void* found = dlsym(RTLD_NEXT, mangled_name);
    if (found == nullptr) {
        __builtin_trap(); // no C++ runtime to forward to: nothing could allocate
    }
    return reinterpret_cast<AllocateFn>(found);
}

void charge(std::size_t bytes) {
    base::ThreadBudget& b = base::budget;
    if (b.active) {
        if (bytes > b.left) {
            if (b.refused == 0) {
                b.refused = bytes;
            }
            throw std::bad_alloc();
        }
        b.left -= bytes;
    }
}

} // namespace

static_assert(sizeof(std::size_t) == sizeof(unsigned long), "the mangled names below take unsigned long");

void* operator new(std::size_t bytes) {
    static const AllocateFn allocate = next_definition("_Znwm");
    charge(bytes);
    return allocate(bytes);
}

void* operator new[](std::size_t bytes) {
    static const AllocateFn allocate = next_definition("_Znam");
    charge(bytes);
    return allocate(bytes);
}

#endif
