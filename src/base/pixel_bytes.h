// base::PixelBytes: a byte vector whose resize leaves new bytes uninitialised. Decoders and mip
// builders overwrite every byte of the buffers they are given, so std::vector's zero-filling was
// pure cost: a second pass over each image and its first-touch page faults on the loading thread
// (about 8 % of the helmet's start-up, BENCHMARKS.md, issue 19).
#pragma once
#include <cstdint>
#include <memory>
#include <new>
#include <utility>
#include <vector>

namespace base {

// std::allocator, except that a value constructed with no arguments is default-initialised
// (left as it is) rather than value-initialised (zeroed).
template <class T>
struct DefaultInitAllocator : std::allocator<T> {
    template <class U>
    struct rebind {
        using other = DefaultInitAllocator<U>;
    };
    DefaultInitAllocator() = default;
    template <class U>
    DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}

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
