// The compact form of a character's rest mesh and weights that the fast kernels read,
// built once per character and cached on it (packedSkin()).
//
// Vertices are grouped in blocks of 16 slots (one AVX-512 register). A slot holds one
// vertex: by default slot v holds vertex v (mesh order), but where it pays the packing
// reorders the vertices by their joint set (SlotOrder below): a block of 16 vertices that
// use the same few joints blends fewer palette joints, at the price of writing each lane's
// result to its own place (vertexOfSlot()). Everything laid out by slot (the rows, the
// packed positions, packPositions/unpackPositions) follows that order.
// Within a block everything is structure-of-arrays: a row of 16 x's, then y's, z's; one
// row of 16 joint indices and one of 16 weights per influence. A block has as many
// influence rows as its widest vertex; narrower vertices are padded with weight 0, so no
// kernel branches per vertex. The price: in mesh order a course model's block has about
// twice the mean count (Model1: 5.64 influences on average, 11.3 rows a block); slots by
// joint set pad much less, since vertices with one joint set have one count. Each vertex's
// influences are sorted heaviest first: DQS and CoR flip signs against the first one.
//
// For LBS a block may also carry a dense joint palette: the distinct joints its 16 vertices
// use, and per palette joint one row of 16 lane weights (0 where a vertex does not use it).
// LBS then blends one broadcast matrix per palette joint instead of fetching one matrix per
// lane and influence row: no permute, no gather, whatever the skeleton's size, and no
// padding to the widest vertex. A block gets a palette when that is cheaper than its rows
// (paletteIsCheaper() in packed_skin.cpp). CoR reads the palettes too, with each joint's
// hemisphere sign from a per-frame table (kernel_args.hpp); DQS always reads the rows.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/rig/character.hpp"
#include "core/math.hpp"
#include "core/rig/skin_weights.hpp"

namespace marionette {

class PackedSkin {
public:
    // Vertices a block holds (the kernels' lane count, kernels/kernel_args.hpp's kBlock),
    // for code outside the skinning module that lays data out block by block (PSD).
    static constexpr int kBlockVertices = 16;

    // The order of vertices in slots. Auto: by joint set where the estimated cost of a call,
    // the scattered stores counted, is lower than in mesh order (packed_skin.cpp); the others
    // force one order (tests, benchmarks): ByJointSet always writes through the slot table.
    enum class SlotOrder { Auto, MeshOrder, ByJointSet };

    PackedSkin() = default;
    // normals: one per vertex (normalized here), or empty for a positions-only skin.
    // Throws std::invalid_argument when the sizes disagree.
    PackedSkin(const std::vector<Vec3>& positions, const std::vector<Vec3>& normals, const SkinWeights& weights,
               SlotOrder order = SlotOrder::Auto);
    // The character's rest mesh with smooth (area-weighted) vertex normals.
    static PackedSkin fromCharacter(const Character& c);

    // Positions (one per vertex, in mesh order) in the packed layout that skinPacked's
    // restPositions takes. `out` is resized; its padding lanes are zero.
    void packPositions(std::span<const Vec3> positions, std::vector<float>& out) const;
    // The inverse: positions in mesh order from that layout. Throws std::invalid_argument
    // when `packed` is not this skin's size.
    void unpackPositions(std::span<const float> packed, std::vector<Vec3>& out) const;

    int vertexCount() const { return vertexCount_; }
    int blockCount() const { return static_cast<int>(blockRow_.size()) - 1; }
    // Slots: blockCount() * kBlockVertices; those past vertexCount() are padding (the last
    // block's), in every order.
    std::size_t slotCount() const { return static_cast<std::size_t>(blockCount()) * kBlockVertices; }
    // Whether the vertices are ordered by joint set, written through the slot table.
    bool permuted() const { return !vertexOfSlot_.empty(); }
    // The vertex slot s holds, -1 for a padding slot.
    int vertexOfSlot(std::size_t s) const {
        if (s >= static_cast<std::size_t>(vertexCount_)) return -1;
        return permuted() ? vertexOfSlot_[s] : static_cast<int>(s);
    }
    // The slot that holds vertex v (0 <= v < vertexCount()).
    std::size_t slotOfVertex(int v) const { return permuted() ? slotOfVertex_[v] : static_cast<std::size_t>(v); }
    // The whole slot -> vertex table, vertexCount() entries; empty in mesh order.
    const std::vector<std::int32_t>& slotVertices() const { return vertexOfSlot_; }
    bool hasNormals() const { return !normals_.empty(); }
    // Skinning needs at least this many joint transforms (highest joint index + 1).
    int requiredJoints() const { return requiredJoints_; }
    // Influence rows over all blocks, times 16: the kernels' work, padding included.
    std::size_t paddedInfluences() const { return joints_.size(); }
    // The bytes one skinning call must move: every packed array it reads (rest positions,
    // normals if asked, joints, weights, block rows) and the outputs it writes, counted as
    // STREAM counts (a written byte once), for the memory floor of `bench skin`; a permuted
    // skin also reads its slot -> vertex table once per output.
    // LBS reads a block's palette instead of its rows where it has one.
    std::size_t bytesPerCall(bool withNormals, bool linearBlend = false) const;

    const std::vector<std::uint32_t>& blockRows() const { return blockRow_; }
    const std::vector<std::int32_t>& joints() const { return joints_; }
    const std::vector<float>& weights() const { return weights_; }
    const std::vector<float>& positions() const { return positions_; }
    const std::vector<float>& normals() const { return normals_; }
    // Block b's palette is entries [paletteRows()[b], paletteRows()[b+1]) of paletteJoints()
    // and, kBlock floats an entry, of paletteWeights(); an empty range: the block has none.
    const std::vector<std::uint32_t>& paletteRows() const { return paletteRow_; }
    const std::vector<std::int32_t>& paletteJoints() const { return paletteJoints_; }
    const std::vector<float>& paletteWeights() const { return paletteWeights_; }
    int paletteBlockCount() const;  // blocks that have a palette

private:
    int vertexCount_ = 0;
    int requiredJoints_ = 0;
    std::vector<std::uint32_t> blockRow_{0};
    std::vector<std::int32_t> joints_;
    std::vector<float> weights_;
    std::vector<float> positions_, normals_;
    std::vector<std::uint32_t> paletteRow_{0};
    std::vector<std::int32_t> paletteJoints_;
    std::vector<float> paletteWeights_;
    std::vector<std::int32_t> vertexOfSlot_;  // empty: mesh order
    std::vector<std::uint32_t> slotOfVertex_;

    void addPalette(std::size_t block);  // after all rows, once requiredJoints_ is known
};

// The character's PackedSkin, built on first use and shared by everything that skins it.
std::shared_ptr<const PackedSkin> packedSkin(const Character& c);

}  // namespace marionette
