#include "base/allocation_budget.h"

#include <cassert>
#include <cstddef>
#include <new>

#include <dlfcn.h>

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

} // namespace base

// The replacements: every non-aligned operator new and delete, each calling the definition that
// follows the executable's (dlsym RTLD_NEXT): libstdc++'s, or GCC's AddressSanitizer runtime's, so
// that a sanitizer still pairs each delete with its new. Deletes are replaced too because clang
// links its sanitizer runtime into the executable, where the next new is libstdc++'s (malloc) and
// the runtime's own delete would take that for a mismatch; there new and delete both reach malloc
// and free, so that build does not check their pairing. Aligned forms stay the runtime's.
namespace {

template <class Function> Function next_definition(const char* mangled_name) {
    void* found = dlsym(RTLD_NEXT, mangled_name);
    if (found == nullptr)
        __builtin_trap(); // no C++ runtime to forward to: nothing could allocate
    return reinterpret_cast<Function>(found);
}

// Whether `bytes` fits what is left of this thread's budget, which it then takes.
bool charge(std::size_t bytes) {
    base::ThreadBudget& b = base::budget;
    if (!b.active)
        return true;
    if (bytes > b.left) {
        if (b.refused == 0)
            b.refused = bytes;
        return false;
    }
    b.left -= bytes;
    return true;
}

using Allocate = void* (*)(std::size_t);
using AllocateNothrow = void* (*)(std::size_t, const std::nothrow_t&);
using Free = void (*)(void*);
using FreeSized = void (*)(void*, std::size_t);
using FreeNothrow = void (*)(void*, const std::nothrow_t&);

} // namespace

static_assert(sizeof(std::size_t) == sizeof(unsigned long), "the mangled names below take unsigned long");

void* operator new(std::size_t bytes) {
    static const Allocate next = next_definition<Allocate>("_Znwm");
    if (!charge(bytes))
        throw std::bad_alloc();
    return next(bytes);
}
void* operator new[](std::size_t bytes) {
    static const Allocate next = next_definition<Allocate>("_Znam");
    if (!charge(bytes))
        throw std::bad_alloc();
    return next(bytes);
}
void* operator new(std::size_t bytes, const std::nothrow_t& tag) noexcept {
    static const AllocateNothrow next = next_definition<AllocateNothrow>("_ZnwmRKSt9nothrow_t");
    return charge(bytes) ? next(bytes, tag) : nullptr;
}
void* operator new[](std::size_t bytes, const std::nothrow_t& tag) noexcept {
    static const AllocateNothrow next = next_definition<AllocateNothrow>("_ZnamRKSt9nothrow_t");
    return charge(bytes) ? next(bytes, tag) : nullptr;
}

void operator delete(void* data) noexcept {
    static const Free next = next_definition<Free>("_ZdlPv");
    next(data);
}
void operator delete[](void* data) noexcept {
    static const Free next = next_definition<Free>("_ZdaPv");
    next(data);
}
void operator delete(void* data, std::size_t bytes) noexcept {
    static const FreeSized next = next_definition<FreeSized>("_ZdlPvm");
    next(data, bytes);
}
void operator delete[](void* data, std::size_t bytes) noexcept {
    static const FreeSized next = next_definition<FreeSized>("_ZdaPvm");
    next(data, bytes);
}
void operator delete(void* data, const std::nothrow_t& tag) noexcept {
    static const FreeNothrow next = next_definition<FreeNothrow>("_ZdlPvRKSt9nothrow_t");
    next(data, tag);
}
void operator delete[](void* data, const std::nothrow_t& tag) noexcept {
    static const FreeNothrow next = next_definition<FreeNothrow>("_ZdaPvRKSt9nothrow_t");
    next(data, tag);
}
