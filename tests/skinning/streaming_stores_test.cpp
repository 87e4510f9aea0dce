// LBS's streaming stores (SkinOptions::streaming, kernels_avx512.cpp StreamStore3) write
// exactly what the ordinary stores write, wherever in a cache line the outputs start, and
// nothing outside them: they differ only in how the bytes reach memory.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "core/skinning/fast_skinning.hpp"
#include "core/skinning/random_rig.hpp"

using namespace marionette;

namespace {

const Vec3 kSentinel(-7.25f, 1e30f, 3.5f);

// `count` vectors starting `skewFloats` floats past a 64-byte line, with sentinels around.
struct SkewedOutput {
    std::vector<Vec3> storage;
    std::size_t first = 0, count = 0;

    SkewedOutput(std::size_t n, int skewFloats) : storage(n + 32, kSentinel), count(n) {
        // Vec3 is 12 bytes: find the first element whose address is skewFloats floats past a line.
        const auto* base = reinterpret_cast<const char*>(storage.data());
        while ((reinterpret_cast<std::uintptr_t>(base + 12 * first) % 64) != static_cast<std::uintptr_t>(4 * skewFloats)) ++first;
        first += 4 * 16 / 12 + 4;  // leave room for sentinels before it (a whole line at least)
        while ((reinterpret_cast<std::uintptr_t>(base + 12 * first) % 64) != static_cast<std::uintptr_t>(4 * skewFloats)) ++first;
    }
    std::span<Vec3> span() { return {storage.data() + first, count}; }
    bool sentinelsIntact() const {
        for (std::size_t i = 0; i < storage.size(); ++i)
            if ((i < first || i >= first + count) && storage[i] != kSentinel) return false;
        return true;
    }
};

void expectStreamingMatchesOrdinary(int vertices, int joints) {
    const RandomRig rig = makeRandomRig(vertices, 4, joints, 11u + static_cast<std::uint32_t>(vertices));
    const PackedSkin packed(rig.positions, rig.normals, rig.weights);
    ASSERT_FALSE(packed.permuted());
    ThreadPool pool(3);
    for (int threads : {1, 3}) {
        for (bool withNormals : {true, false}) {
            SkinOptions ordinary;
            ordinary.pool = &pool;
            ordinary.maxThreads = threads;
            ordinary.streaming = StreamingStores::Never;
            std::vector<Vec3> wantPositions(vertices), wantNormals(withNormals ? vertices : 0);
            skinPacked(packed, BlendKind::LinearBlend, rig.skinTransforms, wantPositions, wantNormals, ordinary);
            for (int skew : {0, 4, 8, 12}) {
                SkinOptions streaming = ordinary;
                streaming.streaming = StreamingStores::Always;
                SkewedOutput positions(vertices, skew), normals(withNormals ? vertices : 0, skew);
                skinPacked(packed, BlendKind::LinearBlend, rig.skinTransforms, positions.span(),
                           withNormals ? normals.span() : std::span<Vec3>{}, streaming);
                const std::string what = std::to_string(vertices) + " vertices, " + std::to_string(joints) + " joints, " +
                                         std::to_string(threads) + " threads, skew " + std::to_string(skew) +
                                         (withNormals ? ", normals" : "");
                for (int v = 0; v < vertices; ++v) {
                    ASSERT_EQ(positions.span()[v], wantPositions[v]) << what << ", position " << v;
                    if (withNormals) ASSERT_EQ(normals.span()[v], wantNormals[v]) << what << ", normal " << v;
                }
                EXPECT_TRUE(positions.sentinelsIntact()) << what;
                EXPECT_TRUE(normals.sentinelsIntact()) << what;
            }
        }
    }
}

}  // namespace

// Sizes: one block; a partial last block; several tasks' worth of blocks (each thread's run
// starts and ends mid-line); palettes (few joints), permutes (18) and whole matrices (200).
TEST(StreamingStores, WriteWhatOrdinaryStoresWrite) {
    for (int vertices : {16, 37, 4099, 40000})
        for (int joints : {3, 18, 200}) expectStreamingMatchesOrdinary(vertices, joints);
}
