// A corrected rest mesh in the PackedSkin layout (what SkinningInputs::packedRestPositions
// takes), kept by its owner between frames: PoseSpaceDeformer::correctedRestPacked fills it
// once for a deformer and method and then rewrites only the blocks its examples move.
// A header of its own so that Instance can hold one without the deformer's includes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

namespace marionette {

struct SkinningMethod;

// Memory on 64-byte boundaries: each packed block (48 floats, 192 bytes) then starts on a
// cache line, which the deformer's streaming stores (whole lines, past the caches) need.
template <class T>
struct CacheLineAllocator {
    using value_type = T;
    static constexpr std::align_val_t kAlignment{64};
    CacheLineAllocator() = default;
    template <class U>
    CacheLineAllocator(const CacheLineAllocator<U>&) {}
    T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlignment)); }
    void deallocate(T* p, std::size_t) { ::operator delete(p, kAlignment); }
    friend bool operator==(const CacheLineAllocator&, const CacheLineAllocator&) { return true; }
};

struct PackedCorrectedRest {
    std::vector<float, CacheLineAllocator<float>> positions;
    std::uint64_t filledFor = 0;  // the deformer's serial() (0: not filled yet)
    const SkinningMethod* method = nullptr;
};

}  // namespace marionette
