#include "core/weights/occlusion_bvh.hpp"

#include <algorithm>
#include <numeric>

namespace marionette {

namespace {

constexpr std::uint32_t kLeafSize = 4;

// Slab test of the segment p + t d, t in [0, 1], against a box.
bool segmentTouchesBox(const Vec3& p, const Vec3& invD, const Eigen::AlignedBox3f& box) {
    float t0 = 0.0f, t1 = 1.0f;
    for (int k = 0; k < 3; ++k) {
        float a = (box.min()[k] - p[k]) * invD[k];
        float b = (box.max()[k] - p[k]) * invD[k];
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
        if (t0 > t1) return false;
    }
    return true;
}

// Moller-Trumbore, restricted to the open segment: hits within a hair of either end do not
// count, so a segment that ends on the surface (or starts on it) is not blocked by it.
bool segmentHitsTriangle(const Vec3& p, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c) {
    constexpr float kEnds = 1e-4f;
    const Vec3 e1 = b - a, e2 = c - a;
    const Vec3 h = d.cross(e2);
    const float det = e1.dot(h);
    if (std::abs(det) < 1e-20f) return false;  // parallel or degenerate
    const float inv = 1.0f / det;
    const Vec3 s = p - a;
    const float u = inv * s.dot(h);
    if (u < 0.0f || u > 1.0f) return false;
    const Vec3 qv = s.cross(e1);
    const float v = inv * d.dot(qv);
    if (v < 0.0f || u + v > 1.0f) return false;
    const float t = inv * e2.dot(qv);
    return t > kEnds && t < 1.0f - kEnds;
}

}  // namespace

OcclusionBvh::OcclusionBvh(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles)
    : positions_(positions), triangles_(triangles) {
    if (triangles_.empty()) return;
    std::vector<Vec3> centroids(triangles_.size());
    for (std::size_t t = 0; t < triangles_.size(); ++t) {
        const auto& [a, b, c] = triangles_[t];
        centroids[t] = (positions_[a] + positions_[b] + positions_[c]) / 3.0f;
    }
    nodes_.reserve(2 * triangles_.size() / kLeafSize + 1);
    build(0, static_cast<std::uint32_t>(triangles_.size()), centroids);
}

std::uint32_t OcclusionBvh::build(std::uint32_t first, std::uint32_t count, std::vector<Vec3>& centroids) {
    const auto index = static_cast<std::uint32_t>(nodes_.size());
    nodes_.emplace_back();
    Eigen::AlignedBox3f box, centroidBox;
    for (std::uint32_t t = first; t < first + count; ++t) {
        for (auto v : triangles_[t]) box.extend(positions_[v]);
        centroidBox.extend(centroids[t]);
    }
    nodes_[index].box = box;
    if (count <= kLeafSize) {
        nodes_[index].first = first;
        nodes_[index].count = count;
        return index;
    }
    // Median split along the longest axis of the centroids.
    int axis = 0;
    centroidBox.sizes().maxCoeff(&axis);
    std::vector<std::uint32_t> order(count);
    std::iota(order.begin(), order.end(), first);
    const std::uint32_t half = count / 2;
    std::nth_element(order.begin(), order.begin() + half, order.end(),
                     [&](std::uint32_t x, std::uint32_t y) { return centroids[x][axis] < centroids[y][axis]; });
    std::vector<Triangle> tris(count);
    std::vector<Vec3> cents(count);
    for (std::uint32_t k = 0; k < count; ++k) {
        tris[k] = triangles_[order[k]];
        cents[k] = centroids[order[k]];
    }
    std::copy(tris.begin(), tris.end(), triangles_.begin() + first);
    std::copy(cents.begin(), cents.end(), centroids.begin() + first);
    build(first, half, centroids);
    const std::uint32_t right = build(first + half, count - half, centroids);
    nodes_[index].right = right;
    return index;
}

bool OcclusionBvh::segmentHits(const Vec3& p, const Vec3& q, std::uint32_t ignoreVertex) const {
    if (nodes_.empty()) return false;
    const Vec3 d = q - p;
    const Vec3 invD = d.cwiseInverse();  // infinities for axis-parallel segments work in the slab test
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        if (!segmentTouchesBox(p, invD, node.box)) continue;
        if (node.count > 0) {
            for (std::uint32_t t = node.first; t < node.first + node.count; ++t) {
                const auto& [a, b, c] = triangles_[t];
                if (a == ignoreVertex || b == ignoreVertex || c == ignoreVertex) continue;
                if (segmentHitsTriangle(p, d, positions_[a], positions_[b], positions_[c])) return true;
            }
        } else {
            const auto self = static_cast<std::uint32_t>(&node - nodes_.data());
            stack[top++] = node.right;
            stack[top++] = self + 1;
        }
    }
    return false;
}

}  // namespace marionette
