#include "core/skinning/packed_skin.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/rig/mesh.hpp"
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

}  // namespace

PackedSkin::PackedSkin(const std::vector<Vec3>& positions, const std::vector<Vec3>& normals, const SkinWeights& w) {
    if (static_cast<int>(positions.size()) != w.vertexCount())
        throw std::invalid_argument("PackedSkin: " + std::to_string(positions.size()) + " positions but " +
                                    std::to_string(w.vertexCount()) + " weight rows");
    if (!normals.empty() && normals.size() != positions.size())
        throw std::invalid_argument("PackedSkin: normals and positions differ in count");
    vertexCount_ = w.vertexCount();
    const int blocks = (vertexCount_ + kBlock - 1) / kBlock;
    positions_.assign(static_cast<std::size_t>(blocks) * 3 * kBlock, 0.0f);
    if (!normals.empty()) normals_.assign(positions_.size(), 0.0f);
    for (int v = 0; v < vertexCount_; ++v) {
        putSoA(positions_, v, positions[v]);
        if (!normals.empty()) {
            const float len = normals[v].norm();
            putSoA(normals_, v, len > 0.0f ? Vec3(normals[v] / len) : Vec3::Zero());
        }
    }

    blockRow_.assign(1, 0);
    std::vector<std::pair<float, std::int32_t>> row;
    for (int b = 0; b < blocks; ++b) {
        const int v0 = b * kBlock, v1 = std::min(v0 + kBlock, vertexCount_);
        int rows = 1;  // at least one: the padding lanes of a last block need a joint too
        for (int v = v0; v < v1; ++v) rows = std::max(rows, w.influenceCount(v));
        const std::size_t first = joints_.size();
        joints_.resize(first + static_cast<std::size_t>(rows) * kBlock, 0);
        weights_.resize(joints_.size(), 0.0f);
        for (int lane = 0; lane < kBlock; ++lane) {
            const int v = v0 + lane;
            row.clear();
            if (v < v1) {
                for (auto i = w.offsets[v]; i < w.offsets[v + 1]; ++i)
                    row.emplace_back(w.weights[i], static_cast<std::int32_t>(w.joints[i]));
            }
            // A lane past the mesh's end gets joint 0 with weight 1, so DQS never normalizes a
            // zero quaternion there. (A real vertex with an empty row stays empty, as in the
            // reference: LBS puts it at the origin, DQS leaves it where it is.)
            if (v >= v1) row.emplace_back(1.0f, 0);
            std::sort(row.begin(), row.end(), [](const auto& a, const auto& b) {
                return a.first != b.first ? a.first > b.first : a.second < b.second;
            });
            for (std::size_t k = 0; k < row.size(); ++k) {
                weights_[first + k * kBlock + lane] = row[k].first;
                joints_[first + k * kBlock + lane] = row[k].second;
                requiredJoints_ = std::max(requiredJoints_, row[k].second + 1);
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
    for (int v = 0; v < vertexCount_; ++v) putSoA(out, v, positions[v]);
}

void PackedSkin::unpackPositions(std::span<const float> packed, std::vector<Vec3>& out) const {
    if (packed.size() != positions_.size())
        throw std::invalid_argument("PackedSkin: " + std::to_string(packed.size()) + " packed coordinates for " +
                                    std::to_string(vertexCount_) + " vertices");
    out.resize(static_cast<std::size_t>(vertexCount_));
    for (int v = 0; v < vertexCount_; ++v) {
        const float* p = packed.data() + static_cast<std::size_t>(v / kBlock) * 3 * kBlock + v % kBlock;
        out[static_cast<std::size_t>(v)] = Vec3(p[0], p[kBlock], p[2 * kBlock]);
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
