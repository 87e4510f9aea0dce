#include "core/skinning/packed_skin.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/rig/mesh.hpp"
#include "core/skinning/huge_pages.hpp"
#include "core/skinning/kernels/kernel_args.hpp"

namespace marionette {

using skinning_detail::kBlock;
static_assert(PackedSkin::kBlockVertices == kBlock, "the public block size is the kernels' lane count");

namespace {

// Writes v's x, y, z into the block's three rows.
void putSoA(std::vector<float>& rows, int v, const Vec3& p) {
    const std::size_t base = static_cast<std::size_t>(v / kBlock) * 3 * kBlock + v % kBlock;
    rows[base] = p.x();
    rows[base + kBlock] = p.y();
    rows[base + 2 * kBlock] = p.z();
}

// Whether LBS should blend a block through a dense palette of `distinct` joints rather than
// through its `rows` influence rows. A row costs, per matrix element, a fetch of each lane's
// joint (a load and a register permute, up to 32 joints) and an FMA; past 32 joints the
// AVX-512 kernel reads a row as 16 whole matrices instead (kernel_args.hpp: per lane an index
// load, a 64-byte load and an FMA, then a share of the block's transpose). A palette joint
// costs one FMA with a broadcast load per element. The costs of a row, in palette joints,
// were measured on the AVX-512 machine of docs/performance.md (loaded; 2026-12-15): about 1.5
// up to 32 joints (Model1: 0.27 against 0.18 ns a vertex) and 2.1 to 2.6 as whole matrices (a
// random 200-joint rig: 12.6 ns a vertex through palettes of about 55 joints, 2.75 ns through
// its 4 rows, less a fixed 0.5 to 1 ns of transform and stores); 1.5 and 2.5 are taken. AVX2
// and SSE2 take the same choice; AVX2 reads rows as whole matrices past 8 joints (measured
// faster than before at 12 to 200 joints), SSE2 fetches them lane by lane.
bool paletteIsCheaper(int distinct, int rows, int skeletonJoints) {
    const int halfRowCost = skeletonJoints <= 32 ? 3 : 5;
    return 2 * distinct <= rows * halfRowCost;
}

// Each vertex's joints of non-zero weight, sorted by index: its joint set.
struct JointSets {
    std::vector<std::uint32_t> offsets{0};
    std::vector<std::uint32_t> joints;
    std::span<const std::uint32_t> of(int v) const { return {joints.data() + offsets[v], joints.data() + offsets[v + 1]}; }
};

JointSets jointSetsOf(const SkinWeights& w) {
    JointSets s;
    for (int v = 0; v < w.vertexCount(); ++v) {
        const std::size_t first = s.joints.size();
        for (auto i = w.offsets[v]; i < w.offsets[v + 1]; ++i)
            if (w.weights[i] != 0.0f) s.joints.push_back(w.joints[i]);
        std::sort(s.joints.begin() + static_cast<std::ptrdiff_t>(first), s.joints.end());
        s.joints.erase(std::unique(s.joints.begin() + static_cast<std::ptrdiff_t>(first), s.joints.end()), s.joints.end());
        s.offsets.push_back(static_cast<std::uint32_t>(s.joints.size()));
    }
    return s;
}

// The estimated LBS cost of a call with vertices in slots by `order` (slot -> vertex), in
// palette joints (one broadcast matrix blended into a block, 12 FMAs): per block the cheaper
// of its palette and its rows, as addPalette chooses (a row costs 1.5 or 2.5 palette joints,
// paletteIsCheaper). The transform and the stores cost the same in every order.
double estimatedBlendCost(const std::vector<std::int32_t>& order, const SkinWeights& w, const JointSets& sets,
                          int skeletonJoints) {
    const double rowCost = skeletonJoints <= 32 ? 1.5 : 2.5;
    double cost = 0.0;
    std::vector<std::uint32_t> distinct;
    for (std::size_t s0 = 0; s0 < order.size(); s0 += kBlock) {
        const std::size_t s1 = std::min(order.size(), s0 + kBlock);
        int rows = 1;
        distinct.clear();
        for (std::size_t s = s0; s < s1; ++s) {
            rows = std::max(rows, w.influenceCount(order[s]));
            const auto set = sets.of(order[s]);
            distinct.insert(distinct.end(), set.begin(), set.end());
        }
        std::sort(distinct.begin(), distinct.end());
        const auto count = std::unique(distinct.begin(), distinct.end()) - distinct.begin();
        cost += count > 0 ? std::min(static_cast<double>(count), rows * rowCost) : rows * rowCost;
    }
    return cost;
}

// The vertices sorted by joint set (lexicographically on the sorted joint indices, mesh order
// among equal sets) within windows of kOrderWindow vertices: on Model1 a block then touches
// 6.1 joints instead of 15.8 in mesh order (5.8 sorted over the whole mesh, 5.64 influences a
// vertex), while each window's scattered stores stay within 48 KiB of output, in cache.
constexpr std::size_t kOrderWindow = 4096;

std::vector<std::int32_t> orderByJointSet(const JointSets& sets, int vertices) {
    std::vector<std::int32_t> order(static_cast<std::size_t>(vertices));
    for (int v = 0; v < vertices; ++v) order[static_cast<std::size_t>(v)] = v;
    for (std::size_t w0 = 0; w0 < order.size(); w0 += kOrderWindow) {
        const auto first = order.begin() + static_cast<std::ptrdiff_t>(w0);
        const auto last = order.begin() + static_cast<std::ptrdiff_t>(std::min(order.size(), w0 + kOrderWindow));
        std::stable_sort(first, last, [&](std::int32_t a, std::int32_t b) {
            const auto sa = sets.of(a), sb = sets.of(b);
            return std::lexicographical_compare(sa.begin(), sa.end(), sb.begin(), sb.end());
        });
    }
    return order;
}

// What a permuted block pays for writing each lane's vertex to its own place (the kernels'
// storeSlots, kernel_body.inl), in the same palette-joint units, positions and normals
// together. Measured with bench_slot_order on the AVX-512 machine of docs/performance.md
// (loaded; 2026-12-15): the random 13,336 x 4 rig forced into joint-set order blends the
// same rows and takes ~1 ns a vertex longer, 16 ns a block, while a palette joint costs
// ~3.7 ns a block (Model1: ~9 fewer a block save ~33 ns): 4.3, taken as 4.5.
constexpr double kScatterCostPerBlock = 4.5;

}  // namespace

PackedSkin::PackedSkin(const std::vector<Vec3>& positions, const std::vector<Vec3>& normals, const SkinWeights& w,
                       SlotOrder slotOrder) {
    if (static_cast<int>(positions.size()) != w.vertexCount())
        throw std::invalid_argument("PackedSkin: " + std::to_string(positions.size()) + " positions but " +
                                    std::to_string(w.vertexCount()) + " weight rows");
    if (!normals.empty() && normals.size() != positions.size())
        throw std::invalid_argument("PackedSkin: normals and positions differ in count");
    vertexCount_ = w.vertexCount();
    for (const std::uint32_t j : w.joints) requiredJoints_ = std::max(requiredJoints_, static_cast<int>(j) + 1);
    if (vertexCount_ % kBlock != 0) requiredJoints_ = std::max(requiredJoints_, 1);  // the padding lanes' joint 0

    std::vector<std::int32_t> order(static_cast<std::size_t>(vertexCount_));
    for (int v = 0; v < vertexCount_; ++v) order[static_cast<std::size_t>(v)] = v;
    if (slotOrder != SlotOrder::MeshOrder) {
        const JointSets sets = jointSetsOf(w);
        std::vector<std::int32_t> sorted = orderByJointSet(sets, vertexCount_);
        const double blocks = std::ceil(static_cast<double>(vertexCount_) / kBlock);
        const bool pays = estimatedBlendCost(sorted, w, sets, requiredJoints_) + kScatterCostPerBlock * blocks <
                          estimatedBlendCost(order, w, sets, requiredJoints_);
        if (slotOrder == SlotOrder::ByJointSet || (pays && sorted != order)) {
            order = std::move(sorted);
            vertexOfSlot_ = order;
            slotOfVertex_.resize(order.size());
            for (std::size_t s = 0; s < order.size(); ++s) slotOfVertex_[static_cast<std::size_t>(order[s])] = static_cast<std::uint32_t>(s);
        }
    }

    // The arrays the kernels stream go into huge pages where granted (huge_pages.hpp): their
    // sizes first, then the advice, then the writes.
    const int blocks = (vertexCount_ + kBlock - 1) / kBlock;
    // A block has as many rows as its widest vertex, and at least one: the padding lanes of a
    // last block need a joint too.
    std::vector<int> rowsOfBlock(static_cast<std::size_t>(blocks), 1);
    for (int s = 0; s < vertexCount_; ++s) {
        int& rows = rowsOfBlock[static_cast<std::size_t>(s / kBlock)];
        rows = std::max(rows, w.influenceCount(order[static_cast<std::size_t>(s)]));
    }
    std::size_t rowEntries = 0;
    for (const int rows : rowsOfBlock) rowEntries += static_cast<std::size_t>(rows) * kBlock;
    const std::size_t setFloats = static_cast<std::size_t>(blocks) * 3 * kBlock;
    reserveInHugePages(positions_, setFloats);
    positions_.assign(setFloats, 0.0f);
    if (!normals.empty()) {
        reserveInHugePages(normals_, setFloats);
        normals_.assign(setFloats, 0.0f);
    }
    reserveInHugePages(joints_, rowEntries);
    reserveInHugePages(weights_, rowEntries);
    for (int s = 0; s < vertexCount_; ++s) {
        const int v = order[static_cast<std::size_t>(s)];
        putSoA(positions_, s, positions[v]);
        if (!normals.empty()) {
            const float len = normals[v].norm();
            putSoA(normals_, s, len > 0.0f ? Vec3(normals[v] / len) : Vec3::Zero());
        }
    }

    blockRow_.assign(1, 0);
    std::vector<std::pair<float, std::int32_t>> row;
    for (int b = 0; b < blocks; ++b) {
        const int s0 = b * kBlock, s1 = std::min(s0 + kBlock, vertexCount_);
        const int rows = rowsOfBlock[static_cast<std::size_t>(b)];
        const std::size_t first = joints_.size();
        joints_.resize(first + static_cast<std::size_t>(rows) * kBlock, 0);
        weights_.resize(joints_.size(), 0.0f);
        for (int lane = 0; lane < kBlock; ++lane) {
            const int s = s0 + lane;
            row.clear();
            if (s < s1) {
                const int v = order[static_cast<std::size_t>(s)];
                for (auto i = w.offsets[v]; i < w.offsets[v + 1]; ++i)
                    row.emplace_back(w.weights[i], static_cast<std::int32_t>(w.joints[i]));
            }
            // A lane past the mesh's end gets joint 0 with weight 1, so DQS never normalizes a
            // zero quaternion there. (A real vertex with an empty row stays empty, as in the
            // reference: LBS puts it at the origin, DQS leaves it where it is.)
            if (s >= s1) row.emplace_back(1.0f, 0);
            std::sort(row.begin(), row.end(), [](const auto& a, const auto& b) {
                return a.first != b.first ? a.first > b.first : a.second < b.second;
            });
            for (std::size_t k = 0; k < row.size(); ++k) {
                weights_[first + k * kBlock + lane] = row[k].first;
                joints_[first + k * kBlock + lane] = row[k].second;
            }
        }
        blockRow_.push_back(static_cast<std::uint32_t>(joints_.size() / kBlock));
    }
    for (int b = 0; b < blocks; ++b) addPalette(b);
}

void PackedSkin::addPalette(std::size_t b) {
    const std::size_t r0 = blockRow_[b], r1 = blockRow_[b + 1];
    std::vector<std::int32_t> distinct;
    for (std::size_t i = r0 * kBlock; i < r1 * kBlock; ++i)
        if (weights_[i] != 0.0f) distinct.push_back(joints_[i]);
    std::sort(distinct.begin(), distinct.end());  // by joint: neighbouring table entries
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    if (!distinct.empty() && paletteIsCheaper(static_cast<int>(distinct.size()), static_cast<int>(r1 - r0), requiredJoints_)) {
        const std::size_t first = paletteJoints_.size();
        paletteJoints_.insert(paletteJoints_.end(), distinct.begin(), distinct.end());
        paletteWeights_.resize(paletteJoints_.size() * kBlock, 0.0f);
        for (std::size_t i = r0 * kBlock; i < r1 * kBlock; ++i) {
            if (weights_[i] == 0.0f) continue;  // padding, or a zero weight: adds nothing
            const auto at = std::lower_bound(distinct.begin(), distinct.end(), joints_[i]) - distinct.begin();
            paletteWeights_[(first + static_cast<std::size_t>(at)) * kBlock + i % kBlock] += weights_[i];
        }
    }
    paletteRow_.push_back(static_cast<std::uint32_t>(paletteJoints_.size()));
}

int PackedSkin::paletteBlockCount() const {
    int n = 0;
    for (std::size_t b = 0; b + 1 < paletteRow_.size(); ++b) n += paletteRow_[b + 1] > paletteRow_[b];
    return n;
}

void PackedSkin::packPositions(std::span<const Vec3> positions, std::vector<float>& out) const {
    if (static_cast<int>(positions.size()) != vertexCount_)
        throw std::invalid_argument("PackedSkin: " + std::to_string(positions.size()) + " positions for " +
                                    std::to_string(vertexCount_) + " vertices");
    out.assign(positions_.size(), 0.0f);
    for (int v = 0; v < vertexCount_; ++v) putSoA(out, static_cast<int>(slotOfVertex(v)), positions[v]);
}

void PackedSkin::unpackPositions(std::span<const float> packed, std::vector<Vec3>& out) const {
    if (packed.size() != positions_.size())
        throw std::invalid_argument("PackedSkin: " + std::to_string(packed.size()) + " packed coordinates for " +
                                    std::to_string(vertexCount_) + " vertices");
    out.resize(static_cast<std::size_t>(vertexCount_));
    for (int s = 0; s < vertexCount_; ++s) {
        const float* p = packed.data() + static_cast<std::size_t>(s / kBlock) * 3 * kBlock + s % kBlock;
        out[static_cast<std::size_t>(vertexOfSlot(static_cast<std::size_t>(s)))] = Vec3(p[0], p[kBlock], p[2 * kBlock]);
    }
}

std::size_t PackedSkin::bytesPerCall(bool withNormals, bool linearBlend) const {
    const std::size_t perVertexSet = positions_.size() * sizeof(float);  // one packed x, y, z set
    const std::size_t output = static_cast<std::size_t>(vertexCount_) * 3 * sizeof(float);
    std::size_t rowsRead = joints_.size();  // row entries, one joint and one weight each
    std::size_t bytes = perVertexSet + output + blockRow_.size() * sizeof(std::uint32_t);
    if (linearBlend) {
        for (std::size_t b = 0; b + 1 < paletteRow_.size(); ++b)
            if (paletteRow_[b + 1] > paletteRow_[b]) rowsRead -= (blockRow_[b + 1] - blockRow_[b]) * kBlock;
        bytes += paletteRow_.size() * sizeof(std::uint32_t) + paletteJoints_.size() * sizeof(std::int32_t) +
                 paletteWeights_.size() * sizeof(float);
    }
    bytes += rowsRead * (sizeof(std::int32_t) + sizeof(float));
    if (withNormals) bytes += perVertexSet + output;
    bytes += vertexOfSlot_.size() * sizeof(std::int32_t) * (withNormals ? 2 : 1);
    return bytes;
}

std::shared_ptr<const PackedSkin> packedSkin(const Character& c) {
    return c.derived.get<PackedSkin>("packed skin", [&] { return std::make_shared<const PackedSkin>(PackedSkin::fromCharacter(c)); });
}

PackedSkin PackedSkin::fromCharacter(const Character& c) {
    std::vector<Vec3> normals;
    vertexNormals(c.mesh.positions, c.mesh.triangles, normals);
    return PackedSkin(c.mesh.positions, normals, c.weights);
}

}  // namespace marionette
