#include "core/skinning/packed_skin.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/rig/mesh.hpp"
#include "core/skinning/kernels/kernel_args.hpp"

namespace marionette {

using skinning_detail::kBlock;

namespace {

// Writes v's x, y, z into the block's three rows.
void putSoA(std::vector<float>& rows, int v, const Vec3& p) {
    const std::size_t base = static_cast<std::size_t>(v / kBlock) * 3 * kBlock + v % kBlock;
    rows[base] = p.x();
    rows[base + kBlock] = p.y();
    rows[base + 2 * kBlock] = p.z();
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
}

void PackedSkin::packPositions(std::span<const Vec3> positions, std::vector<float>& out) const {
    if (static_cast<int>(positions.size()) != vertexCount_)
        throw std::invalid_argument("PackedSkin: " + std::to_string(positions.size()) + " positions for " +
                                    std::to_string(vertexCount_) + " vertices");
    out.assign(positions_.size(), 0.0f);
    for (int v = 0; v < vertexCount_; ++v) putSoA(out, v, positions[v]);
}

std::size_t PackedSkin::bytesPerCall(bool withNormals) const {
    const std::size_t perVertexSet = positions_.size() * sizeof(float);  // one packed x, y, z set
    const std::size_t output = static_cast<std::size_t>(vertexCount_) * 3 * sizeof(float);
    std::size_t bytes = perVertexSet + output + joints_.size() * sizeof(std::int32_t) +
                        weights_.size() * sizeof(float) + blockRow_.size() * sizeof(std::uint32_t);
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
