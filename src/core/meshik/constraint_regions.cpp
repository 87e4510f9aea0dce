#include "core/meshik/constraint_regions.hpp"

#include <cassert>
#include <numeric>

namespace marionette::meshik {

namespace {
// Union-find over vertices, with path halving.
struct Pieces {
    std::vector<int> parent;
    explicit Pieces(int n) : parent(static_cast<std::size_t>(n)) { std::iota(parent.begin(), parent.end(), 0); }
    int find(int v) {
        while (parent[v] != v) v = parent[v] = parent[parent[v]];
        return v;
    }
    void join(int a, int b) { parent[find(a)] = find(b); }
};
}  // namespace

ConstraintRegions constraintRegions(const GradientOperator& gradient, std::span<const int> handles,
                                    std::span<const int> frozen) {
    const int n = gradient.vertexCount();
    ConstraintRegions r;
    r.role.assign(static_cast<std::size_t>(n), VertexRole::Free);
    for (int v : frozen) {
        assert(v >= 0 && v < n);
        r.role[v] = VertexRole::Frozen;
    }
    for (int v : handles) {
        assert(v >= 0 && v < n);
        r.role[v] = VertexRole::Handle;
    }

    // The energy: every kept triangle but those frozen all round.
    std::vector<char> used(static_cast<std::size_t>(n), 0);
    Pieces pieces(n);
    r.frameWeights.resize(static_cast<std::size_t>(gradient.frameCount()));
    for (int j = 0; j < gradient.frameCount(); ++j) {
        const TriangleFrame& f = gradient.frames()[j];
        bool allFrozen = true;
        for (auto v : f.vertices) allFrozen = allFrozen && r.role[v] == VertexRole::Frozen;
        r.frameWeights[j] = allFrozen ? 0.0 : f.area;
        if (allFrozen) continue;
        for (auto v : f.vertices) used[v] = 1;
        pieces.join(static_cast<int>(f.vertices[0]), static_cast<int>(f.vertices[1]));
        pieces.join(static_cast<int>(f.vertices[0]), static_cast<int>(f.vertices[2]));
    }

    // A piece is held when one of its vertices is pinned; otherwise its first vertex is.
    std::vector<char> held(static_cast<std::size_t>(n), 0);
    for (int v = 0; v < n; ++v)
        if (r.role[v] != VertexRole::Free && used[v]) held[pieces.find(v)] = 1;
    for (int v = 0; v < n; ++v) {
        if (r.role[v] != VertexRole::Free) continue;
        const int piece = pieces.find(v);
        if (!used[v] || !held[piece]) {
            r.role[v] = VertexRole::Anchor;
            r.anchors.push_back(v);
            held[piece] = 1;
        }
    }

    r.unknown.assign(static_cast<std::size_t>(n), -1);
    for (int v = 0; v < n; ++v)
        if (r.role[v] == VertexRole::Free) r.unknown[v] = r.unknownCount++;
    return r;
}

}  // namespace marionette::meshik
