// What a SIMD skinning kernel reads and writes, as raw pointers only.
//
// This header is shared by the dispatcher and by the per-instruction-set kernel files
// (kernels_avx512.cpp, kernels_avx2.cpp, kernels_sse2.cpp). Those files are compiled with
// their own -m flags, so they must not include Eigen or the standard containers: an inline
// function compiled there with AVX-512 could be picked by the linker for the whole program
// and crash an older CPU. Plain pointers keep them self-contained.
#pragma once

#include <cstddef>
#include <cstdint>

namespace marionette::skinning_detail {

// Vertices are processed in blocks of kBlock lanes (one AVX-512 register; AVX2 and SSE
// kernels take a block in 2 or 4 steps). Every per-block row below has kBlock entries.
inline constexpr int kBlock = 16;

// The joint table holds one row per transform element, each row with `tableStride`
// entries (one per joint, padded with zeros to a multiple of kBlock):
//   LBS: 12 rows, the 3x4 matrix M_j = T_j * B_j^-1 column by column
//        (m00 m10 m20, m01 m11 m21, m02 m12 m22, t0 t1 t2);
//   DQS: 8 rows, the unit dual quaternion (real w x y z, dual w x y z);
//   CoR: 16 rows, LBS's 12 and then the unit quaternion of M_j's rotation (w x y z);
//        then, for skeletons of up to kCorPaletteJoints joints, one hemisphere row per
//        joint: row kCorRows + j, entry h = the sign bit of q_j . q_h (+0 or -0), the sign
//        CoR's blend gives joint j's weight in a vertex whose heaviest joint is h. With those rows CoR
//        reads the blocks' palettes as LBS does; beyond that size (a J x J table each frame)
//        it reads the rows.
inline constexpr int kLbsRows = 12;
inline constexpr int kDqsRows = 8;
inline constexpr int kCorRows = 16;
inline constexpr int kCorPaletteJoints = 128;

// LBS on AVX-512 past a two-register permute's reach (more than 32 joints), and on AVX2 past
// one register's (8), reads a block's rows as whole matrices instead of permuting or
// gathering: per vertex and influence, the joint's 3x4 matrix is one
// 64-byte row of `jointMatrices` (16 floats: the 12 of the table above in the same order, then
// 4 zeros), loaded whole and multiplied by the broadcast weight; the block's 16 blended
// matrices are then transposed to the lanes' layout. Its cost does not grow with the joint
// count. (A block with a palette reads the palette: the packing gives one only where it is
// the cheaper, packed_skin.cpp.) Palettes read their broadcast elements from `jointMatrices`
// too: a joint's 12 elements at constant offsets, where the table would need a stride each.

enum class KernelMethod : std::uint8_t { LinearBlend, DualQuaternion, CenterOfRotation };

struct KernelArgs {
    KernelMethod method = KernelMethod::LinearBlend;
    // Block b's influences are rows [blockRow[b], blockRow[b+1]) of `joints` and `weights`;
    // a vertex with fewer influences than its block's widest one is padded with weight 0.
    const std::uint32_t* blockRow = nullptr;
    const std::int32_t* joints = nullptr;
    const float* weights = nullptr;
    // LBS (and CoR, see kCorPaletteJoints), where a block has one: its dense palette (packed_skin.hpp). Block b's palette
    // is entries [paletteRow[b], paletteRow[b+1]) of paletteJoints and, kBlock lane weights
    // an entry, of paletteWeights; an empty range means the rows above. nullptr: rows only.
    const std::uint32_t* paletteRow = nullptr;
    const std::int32_t* paletteJoints = nullptr;
    const float* paletteWeights = nullptr;
    // Bind positions (and normals) per block: x row, y row, z row.
    const float* bindPositions = nullptr;
    const float* bindNormals = nullptr;  // nullptr: positions only
    // CoR only: each vertex's center of rotation, in the same layout as bindPositions.
    const float* centers = nullptr;
    // CoR only: every pair of the table's quaternions that shares a vertex has a dot >= 0
    // (the hemisphere rows hold no sign where any vertex would read it), so no vertex flips
    // a weight and the kernel reads no hemisphere (fast_skinning.cpp, fillCorHemisphereRows).
    bool corOneHemisphere = false;
    const float* table = nullptr;
    int tableStride = 0;
    // LBS (always set for it) and CoR's palettes: the same matrices joint by joint, 16 floats
    // each, 64-byte aligned (above); for CoR the last 4 hold the joint's quaternion (w x y z).
    const float* jointMatrices = nullptr;
    int jointCount = 0;
    std::size_t vertexCount = 0;
    float* outPositions = nullptr;  // vertexCount * 3 floats, x y z per vertex
    float* outNormals = nullptr;    // same, or nullptr for positions only
    // Slot s's vertex (PackedSkin::vertexOfSlot), vertexCount entries; nullptr: slot s holds
    // vertex s and a block's outputs are contiguous. Every kernel writes through storeSlots
    // (kernel_body.inl).
    const std::int32_t* vertexOfSlot = nullptr;
    // LBS: how many blocks ahead of the one it skins the kernel asks for a block's data
    // (kernel_body.inl, prefetchLinearBlendBlock); 0: none.
    std::size_t prefetchBlocks = 0;
};

// One instruction set's kernels: skins blocks [blockBegin, blockEnd).
using BlockKernel = void (*)(const KernelArgs& args, std::size_t blockBegin, std::size_t blockEnd);

void skinBlocksSse2(const KernelArgs& args, std::size_t blockBegin, std::size_t blockEnd);
void skinBlocksAvx2(const KernelArgs& args, std::size_t blockBegin, std::size_t blockEnd);
void skinBlocksAvx512(const KernelArgs& args, std::size_t blockBegin, std::size_t blockEnd);

// STREAM's triad a[i] = b[i] + s * c[i] at each instruction set's width (stream_triad.cpp).
using TriadKernel = void (*)(float* a, const float* b, const float* c, float s, std::size_t n);
void triadSse2(float* a, const float* b, const float* c, float s, std::size_t n);
void triadAvx2(float* a, const float* b, const float* c, float s, std::size_t n);
void triadAvx512(float* a, const float* b, const float* c, float s, std::size_t n);

}  // namespace marionette::skinning_detail
