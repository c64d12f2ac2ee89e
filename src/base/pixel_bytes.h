// base::PixelBytes: a byte vector whose resize leaves new bytes uninitialised, and whose large
// buffers are placed on 2 MiB boundaries and advised for huge pages (base/heap.h). Decoders and mip
// builders overwrite every byte of the buffers they are given, so zero-filling would be pure cost:
// a second pass over each image and its first-touch page faults on the loading thread (about 8 %
// of the helmet's start-up).
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <utility>
#include <vector>

#include "base/heap.h"

namespace base {

// std::allocator, except that a value constructed with no arguments is default-initialised
// (left as it is) rather than value-initialised (zeroed), and that an allocation of a huge page or
// more starts on a huge-page boundary and is advised for huge pages before anything touches it.
template <class T>
struct DefaultInitAllocator : std::allocator<T> {
    template <class U>
    struct rebind {
        using other = DefaultInitAllocator<U>;
    };
    DefaultInitAllocator() = default;
    template <class U>
    DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}

    T* allocate(size_t n) {
        if (n * sizeof(T) < HUGE_PAGE_BYTES)
            return std::allocator<T>::allocate(n);
        void* data = ::operator new(n * sizeof(T), std::align_val_t(HUGE_PAGE_BYTES));
        advise_huge_pages(data, n * sizeof(T));
        return static_cast<T*>(data);
    }
    void deallocate(T* data, size_t n) noexcept {
        if (n * sizeof(T) < HUGE_PAGE_BYTES)
            std::allocator<T>::deallocate(data, n);
        else
            ::operator delete(data, std::align_val_t(HUGE_PAGE_BYTES));
    }

    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        if constexpr (sizeof...(Args) == 0)
            ::new (static_cast<void*>(p)) U;
        else
            ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};

using PixelBytes = std::vector<uint8_t, DefaultInitAllocator<uint8_t>>;

} // namespace base
