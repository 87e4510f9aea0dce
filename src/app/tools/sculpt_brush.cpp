#include "app/tools/sculpt_brush.hpp"

#include <algorithm>

namespace marionette::app {

std::optional<float> rayHitMesh(const Vec3& origin, const Vec3& direction, std::span<const Vec3> p,
                                std::span<const Triangle> triangles) {
    // Moller-Trumbore, both faces: a brush works on whichever side faces the eye.
    std::optional<float> best;
    for (const Triangle& tri : triangles) {
        const Vec3 a = p[tri[0]], e1 = p[tri[1]] - a, e2 = p[tri[2]] - a;
        const Vec3 h = direction.cross(e2);
        const float det = e1.dot(h);
        if (std::abs(det) < 1e-12f) continue;
        const float inv = 1.0f / det;
        const Vec3 s = origin - a;
        const float u = inv * s.dot(h);
        if (u < 0.0f || u > 1.0f) continue;
        const Vec3 q = s.cross(e1);
        const float v = inv * direction.dot(q);
        if (v < 0.0f || u + v > 1.0f) continue;
        const float t = inv * e2.dot(q);
        if (t > 0.0f && (!best || t < *best)) best = t;
    }
    return best;
}

float brushFalloff(float distance, float radius) {
    if (radius <= 0.0f || distance >= radius) return 0.0f;
    const float x = distance / radius;
    const float k = 1.0f - x * x;
    return k * k;
}

BrushFootprint brushFootprint(std::span<const Vec3> positions, const Vec3& center, float radius) {
    BrushFootprint out;
    for (std::size_t i = 0; i < positions.size(); ++i) {
        const float w = brushFalloff((positions[i] - center).norm(), radius);
        if (w <= 0.0f) continue;
        out.vertices.push_back(std::uint32_t(i));
        out.weights.push_back(w);
    }
    return out;
}

void grab(const BrushFootprint& footprint, std::span<const Vec3> start, const Vec3& offset, float strength,
          std::span<Vec3> positions) {
    for (std::size_t k = 0; k < footprint.vertices.size(); ++k) {
        const std::uint32_t v = footprint.vertices[k];
        positions[v] = start[v] + (footprint.weights[k] * strength) * offset;
    }
}

VertexNeighbors::VertexNeighbors(const Mesh& mesh) {
    const std::size_t n = mesh.positions.size();
    std::vector<std::vector<std::uint32_t>> lists(n);
    for (const Triangle& t : mesh.triangles)
        for (int e = 0; e < 3; ++e) {
            const std::uint32_t a = t[e], b = t[(e + 1) % 3];
            lists[a].push_back(b);
            lists[b].push_back(a);
        }
    offsets.assign(1, 0);
    for (auto& l : lists) {
        std::sort(l.begin(), l.end());
        l.erase(std::unique(l.begin(), l.end()), l.end());
        neighbors.insert(neighbors.end(), l.begin(), l.end());
        offsets.push_back(std::uint32_t(neighbors.size()));
    }
}

void smooth(const BrushFootprint& footprint, const VertexNeighbors& neighbors, float strength,
            std::span<Vec3> positions) {
    std::vector<Vec3> moved(footprint.vertices.size());
    for (std::size_t k = 0; k < footprint.vertices.size(); ++k) {
        const std::uint32_t v = footprint.vertices[k];
        const std::uint32_t begin = neighbors.offsets[v], end = neighbors.offsets[v + 1];
        if (begin == end) {
            moved[k] = positions[v];
            continue;
        }
        Vec3 mean = Vec3::Zero();
        for (std::uint32_t i = begin; i < end; ++i) mean += positions[neighbors.neighbors[i]];
        mean /= float(end - begin);
        moved[k] = positions[v] + std::clamp(footprint.weights[k] * strength, 0.0f, 1.0f) * (mean - positions[v]);
    }
    for (std::size_t k = 0; k < footprint.vertices.size(); ++k) positions[footprint.vertices[k]] = moved[k];
}

}  // namespace marionette::app
