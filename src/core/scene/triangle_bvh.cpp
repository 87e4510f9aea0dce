#include "core/scene/triangle_bvh.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace marionette {

namespace {
constexpr std::uint32_t kLeafSize = 4;

// Slab test: where the ray enters the box, or a value past tMax when it misses it.
float entry(const Vec3& lo, const Vec3& hi, const Vec3& origin, const Vec3& inverse, float tMax) {
    float near = 0.0f, far = tMax;
    for (int a = 0; a < 3; ++a) {
        float t0 = (lo[a] - origin[a]) * inverse[a], t1 = (hi[a] - origin[a]) * inverse[a];
        if (t0 > t1) std::swap(t0, t1);
        near = t0 > near ? t0 : near;  // NaN (0 * inf on a slab's plane) leaves near and far alone
        far = t1 < far ? t1 : far;
        if (near > far) return tMax * 2.0f + 1.0f;
    }
    return near;
}
}  // namespace

void TriangleBvh::build(std::span<const Vec3> positions, std::span<const Triangle> triangles) {
    positions_.assign(positions.begin(), positions.end());
    triangles_.assign(triangles.begin(), triangles.end());
    original_.resize(triangles.size());
    std::iota(original_.begin(), original_.end(), 0u);
    std::vector<Vec3> centroids(triangles.size());
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        const Triangle& tri = triangles[t];
        centroids[t] = (positions_[tri[0]] + positions_[tri[1]] + positions_[tri[2]]) / 3.0f;
    }
    nodes_.clear();
    if (triangles.empty()) return;
    nodes_.reserve(2 * triangles.size() / kLeafSize + 1);
    build(0, static_cast<std::uint32_t>(triangles.size()), centroids);
}

std::uint32_t TriangleBvh::build(std::uint32_t first, std::uint32_t count, std::vector<Vec3>& centroids) {
    const std::uint32_t index = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back(Node{});
    if (count <= kLeafSize) {
        nodes_[index].first = first;
        nodes_[index].count = count;
        boxOfLeaf(nodes_[index]);
        return index;
    }
    Vec3 lo = centroids[first], hi = lo;
    for (std::uint32_t t = first + 1; t < first + count; ++t) {
        lo = lo.cwiseMin(centroids[t]);
        hi = hi.cwiseMax(centroids[t]);
    }
    int axis = 0;
    (hi - lo).maxCoeff(&axis);
    // Sort triangles, their original indices and centroids together by the axis' median.
    std::vector<std::uint32_t> order(count);
    std::iota(order.begin(), order.end(), first);
    const std::uint32_t half = count / 2;
    std::nth_element(order.begin(), order.begin() + half, order.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return centroids[a][axis] < centroids[b][axis]; });
    std::vector<Triangle> tris(count);
    std::vector<std::uint32_t> orig(count);
    std::vector<Vec3> cents(count);
    for (std::uint32_t k = 0; k < count; ++k) {
        tris[k] = triangles_[order[k]];
        orig[k] = original_[order[k]];
        cents[k] = centroids[order[k]];
    }
    std::copy(tris.begin(), tris.end(), triangles_.begin() + first);
    std::copy(orig.begin(), orig.end(), original_.begin() + first);
    std::copy(cents.begin(), cents.end(), centroids.begin() + first);

    build(first, half, centroids);
    const std::uint32_t right = build(first + half, count - half, centroids);
    Node& node = nodes_[index];
    node.right = right;
    node.lo = nodes_[index + 1].lo.cwiseMin(nodes_[right].lo);
    node.hi = nodes_[index + 1].hi.cwiseMax(nodes_[right].hi);
    return index;
}

void TriangleBvh::boxOfLeaf(Node& node) const {
    Vec3 lo = positions_[triangles_[node.first][0]], hi = lo;
    for (std::uint32_t t = node.first; t < node.first + node.count; ++t)
        for (std::uint32_t corner : triangles_[t]) {
            lo = lo.cwiseMin(positions_[corner]);
            hi = hi.cwiseMax(positions_[corner]);
        }
    node.lo = lo;
    node.hi = hi;
}

void TriangleBvh::refit(std::span<const Vec3> positions) {
    positions_.assign(positions.begin(), positions.end());
    // Children come after their parents: refit from the last node back.
    for (std::size_t i = nodes_.size(); i-- > 0;) {
        Node& node = nodes_[i];
        if (node.count > 0) {
            boxOfLeaf(node);
        } else {
            node.lo = nodes_[i + 1].lo.cwiseMin(nodes_[node.right].lo);
            node.hi = nodes_[i + 1].hi.cwiseMax(nodes_[node.right].hi);
        }
    }
}

RayHit TriangleBvh::intersect(const Vec3& origin, const Vec3& direction, float tMax) const {
    RayHit hit;
    if (nodes_.empty()) return hit;
    const Vec3 inverse = direction.cwiseInverse();
    float best = tMax;
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        if (entry(node.lo, node.hi, origin, inverse, best) >= best) continue;
        if (node.count == 0) {
            const std::uint32_t left = static_cast<std::uint32_t>(&node - nodes_.data()) + 1;
            // Nearer child last, so it is visited first.
            const float tl = entry(nodes_[left].lo, nodes_[left].hi, origin, inverse, best);
            const float tr = entry(nodes_[node.right].lo, nodes_[node.right].hi, origin, inverse, best);
            if (top + 2 > 64) continue;  // deeper than any median split of 2^32 triangles
            if (tl < tr) {
                if (tr < best) stack[top++] = node.right;
                if (tl < best) stack[top++] = left;
            } else {
                if (tl < best) stack[top++] = left;
                if (tr < best) stack[top++] = node.right;
            }
            continue;
        }
        for (std::uint32_t t = node.first; t < node.first + node.count; ++t) {
            // Moller-Trumbore, both sides.
            const Vec3& a = positions_[triangles_[t][0]];
            const Vec3 e1 = positions_[triangles_[t][1]] - a, e2 = positions_[triangles_[t][2]] - a;
            const Vec3 p = direction.cross(e2);
            const float det = e1.dot(p);
            if (std::abs(det) < 1e-20f) continue;
            const float invDet = 1.0f / det;
            const Vec3 s = origin - a;
            const float u = s.dot(p) * invDet;
            if (u < 0.0f || u > 1.0f) continue;
            const Vec3 q = s.cross(e1);
            const float v = direction.dot(q) * invDet;
            if (v < 0.0f || u + v > 1.0f) continue;
            const float tt = e2.dot(q) * invDet;
            if (tt > 0.0f && tt < best) {
                best = tt;
                hit.triangle = static_cast<int>(original_[t]);
                hit.t = tt;
                hit.u = u;
                hit.v = v;
            }
        }
    }
    return hit;
}

}  // namespace marionette
