#include "core/weights/cotangent_laplacian.hpp"

#include <algorithm>
#include <cstdint>
#include <utility>

namespace marionette {

CotangentLaplacian cotangentLaplacian(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles,
                                      double areaEpsilon) {
    CotangentLaplacian out;
    const auto n = static_cast<Eigen::Index>(positions.size());
    out.vertexArea.assign(positions.size(), 0.0);
    // Half-cotangents per edge (smaller index first), summed after sorting.
    std::vector<std::pair<std::uint64_t, double>> halfCots;
    halfCots.reserve(triangles.size() * 3);
    for (const auto& tri : triangles) {
        const auto [a, b, c] = tri;
        if (a == b || b == c || a == c) {
            ++out.degenerateTriangles;
            continue;
        }
        const Eigen::Vector3d pa = positions[a].cast<double>(), pb = positions[b].cast<double>(),
                              pc = positions[c].cast<double>();
        const double twiceArea = (pb - pa).cross(pc - pa).norm();
        if (!(0.5 * twiceArea > areaEpsilon)) {
            ++out.degenerateTriangles;
            continue;
        }
        for (auto v : tri) out.vertexArea[v] += twiceArea / 6.0;
        // The cotangent of the angle at corner i weighs the opposite edge (j, k).
        for (int i = 0; i < 3; ++i) {
            const auto vi = tri[i], vj = tri[(i + 1) % 3], vk = tri[(i + 2) % 3];
            const Eigen::Vector3d ej = positions[vj].cast<double>() - positions[vi].cast<double>();
            const Eigen::Vector3d ek = positions[vk].cast<double>() - positions[vi].cast<double>();
            const double cot = std::clamp(ej.dot(ek) / twiceArea, -kMaxCotangent, kMaxCotangent);
            const std::uint64_t key = (std::uint64_t{std::min(vj, vk)} << 32) | std::max(vj, vk);
            halfCots.emplace_back(key, 0.5 * cot);
        }
    }
    std::sort(halfCots.begin(), halfCots.end());
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(halfCots.size() * 4);
    for (std::size_t k = 0; k < halfCots.size();) {
        const std::uint64_t key = halfCots[k].first;
        double w = 0.0;
        for (; k < halfCots.size() && halfCots[k].first == key; ++k) w += halfCots[k].second;
        if (!(w > 0.0)) continue;
        const auto i = static_cast<Eigen::Index>(key >> 32), j = static_cast<Eigen::Index>(key & 0xffffffffu);
        entries.emplace_back(i, j, w);
        entries.emplace_back(j, i, w);
        entries.emplace_back(i, i, -w);
        entries.emplace_back(j, j, -w);
    }
    out.L.resize(n, n);
    out.L.setFromTriplets(entries.begin(), entries.end());  // sums the diagonal contributions
    return out;
}

}  // namespace marionette
