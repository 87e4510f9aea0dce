#include "core/metrics/mesh_parts.hpp"

#include <algorithm>
#include <numeric>
#include <span>

#include "core/weights/weld.hpp"

namespace marionette {

namespace {

struct UnionFind {
    std::vector<std::uint32_t> parent;
    explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
    std::uint32_t find(std::uint32_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    }
    void join(std::uint32_t a, std::uint32_t b) { parent[find(a)] = find(b); }
};

}  // namespace

int MeshParts::closedCount() const { return static_cast<int>(std::count(closed.begin(), closed.end(), 1)); }

MeshParts findMeshParts(const Mesh& mesh) {
    MeshParts parts;
    const std::size_t triangles = mesh.triangles.size();
    parts.partOfTriangle.assign(triangles, -1);
    const Welding welding = weldVertices(mesh.positions, 1e-6f * std::max(boundsOf(mesh.positions).radius(), 1e-6f));
    parts.welded = welding.welded;
    if (triangles == 0) return parts;
    UnionFind sets(welding.positions.size());
    for (const Triangle& t : mesh.triangles) {
        sets.join(welding.welded[t[0]], welding.welded[t[1]]);
        sets.join(welding.welded[t[1]], welding.welded[t[2]]);
    }
    std::vector<int> partOfRoot(welding.positions.size(), -1);
    for (std::size_t t = 0; t < triangles; ++t) {
        int& part = partOfRoot[sets.find(welding.welded[mesh.triangles[t][0]])];
        if (part < 0) part = parts.partCount(), parts.closed.push_back(1);
        parts.partOfTriangle[t] = part;
    }
    // Directed edges: closed means each (a, b) appears once and is matched by one (b, a).
    std::vector<std::pair<std::uint64_t, int>> directed;  // (a << 32 | b, part)
    directed.reserve(3 * triangles);
    for (std::size_t t = 0; t < triangles; ++t) {
        const Triangle& tri = mesh.triangles[t];
        for (int k = 0; k < 3; ++k) {
            const std::uint64_t a = welding.welded[tri[k]], b = welding.welded[tri[(k + 1) % 3]];
            if (a == b) {
                parts.closed[parts.partOfTriangle[t]] = 0;  // a collapsed triangle: no clean surface
                continue;
            }
            directed.emplace_back(a << 32 | b, parts.partOfTriangle[t]);
        }
    }
    std::sort(directed.begin(), directed.end());
    for (std::size_t i = 0; i < directed.size(); ++i) {
        const std::uint64_t e = directed[i].first;
        const bool repeated = (i > 0 && directed[i - 1].first == e) || (i + 1 < directed.size() && directed[i + 1].first == e);
        const std::uint64_t reverse = (e & 0xffffffffu) << 32 | e >> 32;
        const auto it = std::lower_bound(directed.begin(), directed.end(), std::make_pair(reverse, -1));
        const bool matched = it != directed.end() && it->first == reverse;
        if (repeated || !matched) parts.closed[directed[i].second] = 0;
    }
    return parts;
}

double closedVolume(std::span<const Vec3> p, const std::vector<Triangle>& triangles, const MeshParts& parts) {
    double volume = 0;
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        if (!parts.closed[parts.partOfTriangle[t]]) continue;
        const Eigen::Vector3d a = p[triangles[t][0]].cast<double>(), b = p[triangles[t][1]].cast<double>(),
                              c = p[triangles[t][2]].cast<double>();
        volume += a.dot(b.cross(c)) / 6.0;
    }
    return volume;
}

}  // namespace marionette
