// Optimized centers of rotation (Le and Hodgins, SIGGRAPH 2016): the precomputation.
//
// Each vertex i gets a center p*_i, the average of the rest surface weighted by how similar
// its skinning weights are to i's:
//
//     p*_i = sum_t s(w_i, w_t) A_t c_t / sum_t s(w_i, w_t) A_t
//     s(w_p, w_v) = sum_{j != k} w_pj w_pk w_vj w_vk exp(-(w_pj w_vk - w_pk w_vj)^2 / sigma^2)
//
// over the mesh's triangles t (area A_t, centroid c_t, w_t the mean of its corners'
// weights). At run time the vertex turns by the blended quaternion R of its joints and its
// center moves as LBS moves it: v' = R (v - p*) + LBS(p*). A point that shares no pair of
// joints with the rest of the surface has no center: a vertex moved by one joint alone (where
// every center gives the same, rigid result), or one whose similarity to the whole surface
// is negligible. Those fall back to LBS exactly: their center is their own rest position,
// which makes R (v - v) + LBS(v) = LBS(v), so the kernel needs no branch.
//
// Cost: s is non-zero only where two points share two joints, so each vertex visits only
// the triangles that carry the same joint pairs as it does, pair by pair; triangles with
// identical mean weights are merged first (exactly: s depends on the weights alone), and
// so are vertices with identical rows. Within a pair, triangles with nearly the same two
// weights are merged too (CorOptions::weightBins), and pairs whose whole weight could not
// move the center measurably are skipped. The inner sum is vectorized for the CPU's widest
// instruction set and the vertices are spread over the thread pool.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/math.hpp"
#include "core/rig/character.hpp"
#include "core/skinning/thread_pool.hpp"

namespace marionette {

struct CorOptions {
    float sigma = 0.1f;  // the paper's kernel width on weight differences
    // A vertex falls back to LBS when its similarity mass, sum_t s(w_i, w_t) A_t, is below
    // this fraction of s(w_i, w_i) times the surface's area: the center would come from a
    // sliver of the surface, too little to trust.
    double minSimilarityFraction = 1e-6;
    // The triangles' weights of each joint pair are merged on a grid of this many cells a
    // side before the Gaussians are summed (0: not at all, the formula exactly). At 128 the
    // centers of Model1 move by at most 1e-4 of its size (2e-5 on average) and the work
    // drops tenfold.
    int weightBins = 128;
    ThreadPool* pool = nullptr;  // nullptr: ThreadPool::shared()
};

struct CorCenters {
    std::vector<Vec3> centers;           // one per vertex, in the rest mesh's space
    std::vector<std::uint8_t> fallback;  // 1 where the vertex has no center and follows LBS
    int fallbackCount = 0;
    int singleJointCount = 0;  // of the fallbacks, those moved by one joint alone (exact either way)
};

// The centers of `mesh` under `weights` (one row per vertex).
CorCenters computeCorCenters(const Mesh& mesh, const SkinWeights& weights, const CorOptions& options = {});

// The joint pairs that some vertex weighs both of (its row's positive weights), flattened
// (a, b, a, b, ...), each pair once, in the order of a breadth-first walk of the graph they
// make: each pair's `a` is either a joint of an earlier pair or the first of its connected
// group. CoR's kernel compares the quaternions of these pairs only: a vertex's blend turns
// its joints to its heaviest one's hemisphere, so pairs that no vertex holds do not matter
// (skinPacked, corSharedJointPairs). Empty for skeletons the kernels' hemisphere signs do
// not cover (past skinning_detail::kCorPaletteJoints joints).
std::vector<std::int32_t> sharedJointPairs(const SkinWeights& weights);

// The centers of a character, computed on first use and cached on it (Character::derived),
// with a copy in the packed layout that the CoR kernel reads (PackedSkin::packPositions),
// and its weights' shared joint pairs.
struct CorData {
    CorCenters centers;
    std::vector<float> packedCenters;
    std::vector<std::int32_t> sharedJointPairs;
};
std::shared_ptr<const CorData> corData(const Character& character);

}  // namespace marionette
