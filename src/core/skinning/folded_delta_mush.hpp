// Delta mush at the cost of a few LBS passes: the smoothing folded into the weights.
//
// Laplacian smoothing is linear in the positions, and LBS is linear in the joints' matrices,
// so the smoothed LBS position of welded vertex i is itself a blend of the matrices:
//
//     s_i = sum_k (S^N)_ik sum_j w_kj M_j [v_k; 1] = sum_j M_j u_ij,
//     u_ij = sum_k (S^N)_ik w_kj [v_k; 1]     (a 4-vector: a position and a weight),
//
// S the one-pass smoothing operator of DeltaMush. Le and Lewis ("Direct delta mush", 2019)
// start from the same identity. Precomputing u_ij once per character (N smoothing passes
// of each joint's weighted rest positions) turns the N passes over the mesh each frame into
// one blend of 3x4 matrices with a position per influence, which costs what LBS costs per
// influence. Then, per frame: each vertex's frame as DeltaMush::apply builds it (the sum
// of its fan's unnormalized face normals, the tangent towards its first neighbor), with the
// fan's sum taken straight from the smoothed positions of its ring of neighbors, each
// gathered once (no face pass), and the deltas added back.
//
// What changes against DeltaMush::apply (the reference, which smooths the LBS result pass
// by pass): the order of float sums, and the pruning of u's tiny entries. An entry that
// smoothing brought in (not one of the vertex's own influences) whose weight u.w is below
// `prune` times the vertex's heaviest is added to that heaviest entry, which keeps the rest
// pose and any rigid motion of the whole rig exact and elsewhere moves the vertex by at
// most prune times the distance between the two joints' images of it. The rest pose gives
// the rest mesh back because the deltas are taken against the smoothed rest mesh as this
// blend computes it. At the default 1e-5, Model1 keeps 6.1 entries a welded vertex of the
// 8.0 that ten passes spread, and on the four course models, bent, positions stay within
// 7e-6 of the bounding box's diagonal of the reference and normals within 1.1e-3 radians
// (tests/deformers/folded_delta_mush_test.cpp; docs/deformers.md).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/math.hpp"
#include "core/rig/character.hpp"
#include "core/skinning/delta_mush.hpp"
#include "core/skinning/fast_skinning.hpp"

namespace marionette {

class FoldedDeltaMush {
public:
    static constexpr float kDefaultPrune = 1e-5f;

    FoldedDeltaMush(std::shared_ptr<const DeltaMush> mush, const Mesh& mesh, const SkinWeights& weights,
                    float prune = kDefaultPrune, ThreadPool* pool = nullptr);

    int vertexCount() const { return static_cast<int>(vertexWelded_.size()); }
    // The blend's entries per welded vertex, on average (LBS's influences, after smoothing).
    double meanEntries() const;
    // The share of vertex blocks whose points are runs (runBlock_).
    double runBlockShare() const;
    // Whether apply interleaves the blend and the frames band by band (banded_).
    bool banded() const { return banded_; }

    // Delta mush of the rest mesh under `skinTransforms` (M_j, one per joint at least):
    // DeltaMush::apply(LBS(skinTransforms)) without the passes. restOffsets as there.
    void apply(std::span<const Affine> skinTransforms, std::span<Vec3> positions, std::span<Vec3> normals,
               std::span<const Vec3> restOffsets, const SkinOptions& options) const;

private:
    std::shared_ptr<const DeltaMush> mush_;
    int jointCount_ = 0;
    std::size_t weldedCount_ = 0;
    // The blend, welded vertices in blocks of 16 lanes (blendVertex_: lane -> welded vertex,
    // in order of entry count): block b's entries are rows [blendRow_[b], blendRow_[b + 1]),
    // lane l of row r at r * 16 + l; padding has weight 0.
    std::vector<std::uint32_t> blendRow_;
    std::vector<std::int32_t> blendVertex_;
    std::vector<std::uint8_t> blendRun_;  // per block: 1 where its lanes are 16 consecutive welded vertices
    std::size_t smoothedSize_ = 0;  // entries of each smoothed coordinate array (welded vertices, a spare, padding)
    std::vector<std::int32_t> blendJoint_;
    std::vector<float> ux_, uy_, uz_, uw_;
    // Per vertex, in blocks of 16 as well, in slots (slotVertex_: slot -> vertex, sorted
    // by chain length within windows of 1024): its welded vertex, that one's fan as chains
    // of welded neighbors starting at its first neighbor, read as a cycle (rows as in the
    // blend; the normal is the sum of consecutive entries' offsets' cross products), delta
    // and rest normal.
    std::vector<std::int32_t> slotVertex_, vertexWelded_;
    std::vector<std::uint32_t> ringRow_;
    std::vector<std::int32_t> ring_;
    // Per vertex block: 1 where its slots are 16 consecutive vertices, of 16 consecutive
    // welded vertices, and each of its ring rows is 16 consecutive welded vertices (a regular
    // grid's rows, as a tube's): the frames read their points as runs and write theirs in
    // vector stores.
    std::vector<std::uint8_t> runBlock_;
    // Per vertex block: the first blend block it reads; how many blend blocks must be done
    // before it and every block before it can run; whether it reads far (across more than a
    // few windows: it runs after all the blend, and counts in no one's needs). banded_: few
    // blocks read far, as on a mesh whose vertex order follows its surface; apply then
    // blends band by band just ahead of the frames, which read the smoothed positions while
    // they are still in cache.
    std::vector<std::uint32_t> blendLowest_, blendNeeded_;
    std::vector<std::uint8_t> blendFar_;
    bool banded_ = false;
    std::vector<float> dx_, dy_, dz_, nx_, ny_, nz_;
    std::vector<DeltaMush::Frame> restFrames_;  // per welded vertex, of the smoothed rest mesh as the blend gives it
};

// The character's folded delta mush at the default options, cached on it.
std::shared_ptr<const FoldedDeltaMush> foldedDeltaMush(const Character& character);

}  // namespace marionette
