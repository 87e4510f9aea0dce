// The fast skinning kernels: SIMD at the machine's width, threads over vertex ranges.
// The skinning methods (skinning_method.hpp) call them; `marionette bench` times them.
//
//     const auto packed = packedSkin(character);   // once per character, cached on it
//     skinPacked(*packed, BlendKind::DualQuaternion, skinTransforms, positions, normals);
//
// skinTransforms are M_j = T_j * B_j^-1 (skinningTransforms()). Outputs are spans of the
// packed skin's vertex count, in the rest mesh's order; normals may be empty (positions
// only, the fastest).
//
// Normals: the packed rest normals (smooth vertex normals of the rest mesh) carried along,
// for smooth shading and for exporting `vn`: LBS transforms them by the blended linear part
// and renormalizes; DQS rotates them by the blended rotation. Both are unit length (zero
// where the rest normal is zero). They are not face normals of the skinned triangles: flat
// shading takes those from the skinned positions (faceNormals()).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/math.hpp"
#include "core/skinning/packed_skin.hpp"
#include "core/skinning/thread_pool.hpp"

namespace marionette {

// The blends the kernels implement.
enum class BlendKind {
    LinearBlend,       // v' = (sum_j w_j M_j) v
    DualQuaternion,    // Kavan et al. 2007: blend unit dual quaternions, normalize, apply
    CenterOfRotation,  // Le and Hodgins 2016: v' = R (v - p*) + (sum_j w_j M_j) p*, R the blended quaternion
};

// The SIMD instruction sets the kernels are built for. All are compiled into every build;
// the best one the CPU has is picked at run time.
enum class SimdLevel { Sse2, Avx2, Avx512, Best };
const char* simdLevelName(SimdLevel level);  // "sse2", "avx2", "avx512"
bool simdLevelSupported(SimdLevel level);     // does this CPU run it?
SimdLevel bestSimdLevel();                    // the widest supported (never Best)

struct SkinOptions {
    ThreadPool* pool = nullptr;         // nullptr: ThreadPool::shared()
    int maxThreads = 0;                 // 0: all of the pool's threads
    SimdLevel simd = SimdLevel::Best;   // a level the CPU lacks falls back to bestSimdLevel()
};

// Throws std::invalid_argument when skinTransforms has fewer than packed.requiredJoints()
// entries, an output span's size is not the vertex count, or normals are asked of a skin
// without them. restPositions, when given, replaces the packed rest positions: the same
// layout (PackedSkin::packPositions), for a deformer that corrects the rest shape first.
// centers: CenterOfRotation's per-vertex centers p* in that layout too (cor_centers.hpp);
// required for it (std::invalid_argument otherwise), ignored by the other blends.
// corSharedJointPairs: the weights' joint pairs that share a vertex (sharedJointPairs(),
// cor_centers.hpp), for CoR's test of whether any vertex needs a weight's sign flipped;
// empty: every pair of joints is taken to share one (the same result, sometimes slower).
void skinPacked(const PackedSkin& packed, BlendKind blend, std::span<const Affine> skinTransforms,
                std::span<Vec3> positions, std::span<Vec3> normals = {}, const SkinOptions& options = {},
                std::span<const float> restPositions = {}, std::span<const float> centers = {},
                std::span<const std::int32_t> corSharedJointPairs = {});

}  // namespace marionette
