// The fast skinning entry point: every method, SIMD at the machine's width, threads over
// vertex ranges. The one call PosedCharacter, `marionette bench` and the exporters use.
//
//     PackedSkin packed = PackedSkin::fromCharacter(character);   // once per character
//     skin(packed, SkinningMethod::DualQuaternion, skinTransforms, positions, &normals);
//
// skinTransforms are M_j = T_j * B_j^-1 (skinningTransforms()). Output vectors are resized
// to the vertex count, in the bind mesh's order.
//
// Normals: the packed bind normals (smooth vertex normals of the bind mesh) carried along,
// for smooth shading and for exporting `vn`: LBS transforms them by the blended linear part
// and renormalizes; DQS rotates them by the blended rotation. Both are unit length (zero
// where the bind normal is zero). They are not face normals of the skinned triangles: flat
// shading takes those from the skinned positions (faceNormals()).
#pragma once

#include <vector>

#include "core/math.hpp"
#include "core/skinning/packed_skin.hpp"
#include "core/skinning/skinning.hpp"
#include "core/skinning/thread_pool.hpp"

namespace marionette {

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

// normals may be nullptr (positions only, the fastest); with a PackedSkin without normals
// it must be. Throws std::invalid_argument when skinTransforms has fewer than
// packed.requiredJoints() entries or normals are asked of a skin without them.
void skin(const PackedSkin& packed, SkinningMethod method, const AffineList& skinTransforms,
          std::vector<Vec3>& positions, std::vector<Vec3>* normals = nullptr, const SkinOptions& options = {});

}  // namespace marionette
