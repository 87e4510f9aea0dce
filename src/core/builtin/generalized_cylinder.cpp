#include "core/builtin/generalized_cylinder.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace marionette {

namespace {

float smoothstep01(float t) {
    t = std::clamp(t, 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

}  // namespace

std::function<float(float)> profile(std::vector<std::pair<float, float>> knots) {
    return [knots = std::move(knots)](float s) {
        if (s <= knots.front().first) return knots.front().second;
        for (std::size_t k = 1; k < knots.size(); ++k) {
            if (s <= knots[k].first) {
                const auto [s0, v0] = knots[k - 1];
                const auto [s1, v1] = knots[k];
                const float t = (s - s0) / std::max(s1 - s0, 1e-6f);
                const float eased = 0.5f - 0.5f * std::cos(t * 3.14159265f);
                return v0 + (v1 - v0) * eased;
            }
        }
        return knots.back().second;
    };
}

void CharacterBuilder::addTube(const TubeSpec& spec) {
    assert(spec.chain.size() >= 2);
    // The tube's polyline: an extension point before the first joint, then the joints.
    std::vector<Vec3> points;
    std::vector<int> owners;  // owner of the segment starting at points[k]
    const Vec3 first = skeleton_.restWorld(spec.chain[0]).translation();
    const Vec3 second = skeleton_.restWorld(spec.chain[1]).translation();
    const Vec3 axis = (second - first).normalized();
    const int lead = skeleton_.joint(spec.chain[0]).parent >= 0 ? skeleton_.joint(spec.chain[0]).parent : spec.chain[0];
    if (spec.startExtension > 0.0f) {
        points.push_back(first - spec.startExtension * axis);
        owners.push_back(lead);
    }
    for (std::size_t k = 0; k < spec.chain.size(); ++k) {
        points.push_back(skeleton_.restWorld(spec.chain[k]).translation());
        owners.push_back(spec.chain[k]);
    }
    std::vector<float> arc(points.size(), 0.0f);
    for (std::size_t k = 1; k < points.size(); ++k) arc[k] = arc[k - 1] + (points[k] - points[k - 1]).norm();
    const float total = arc.back();
    assert(total > 0.0f);

    // Side axes: one frame for the whole tube (the built-in rigs are straight in bind pose).
    const Vec3 dir = (points.back() - points.front()).normalized();
    Vec3 u = spec.sideHint - spec.sideHint.dot(dir) * dir;
    if (u.norm() < 1e-4f) u = dir.unitOrthogonal();
    u.normalize();
    const Vec3 w = dir.cross(u);

    auto weightsAt = [&](float a) {
        // Segment containing arc length a, and the blend with its neighbor near a joint.
        std::size_t k = 0;
        while (k + 2 < points.size() && a > arc[k + 1]) ++k;
        std::vector<std::pair<std::uint32_t, float>> row;
        const int owner = owners[k];
        // Distance to the nearest interior joint at either end of segment k.
        auto blendWith = [&](std::size_t joint, float signedDist) {
            const float left = arc[joint] - arc[joint - 1];
            const float right = joint + 1 < points.size() ? arc[joint + 1] - arc[joint] : left;
            const float h = spec.blend * std::min(left, right);
            if (h <= 0.0f || std::abs(signedDist) >= h) return false;
            const float t = smoothstep01((signedDist + h) / (2.0f * h));  // 0 on the parent side, 1 on the child side
            const int parentSide = owners[joint - 1], childSide = owners[joint];
            if (parentSide == childSide) return false;
            row.emplace_back(parentSide, 1.0f - t);
            row.emplace_back(childSide, t);
            return true;
        };
        bool blended = false;
        if (k >= 1) blended = blendWith(k, a - arc[k]);
        if (!blended && k + 2 < points.size()) blended = blendWith(k + 1, a - arc[k + 1]);
        if (!blended) row.emplace_back(owner, 1.0f);
        // Merge duplicates (a joint on both sides).
        std::sort(row.begin(), row.end());
        std::vector<std::pair<std::uint32_t, float>> merged;
        for (const auto& e : row) {
            if (!merged.empty() && merged.back().first == e.first) merged.back().second += e.second;
            else merged.push_back(e);
        }
        return merged;
    };
    auto centerAt = [&](float a) {
        std::size_t k = 0;
        while (k + 2 < points.size() && a > arc[k + 1]) ++k;
        const float len = std::max(arc[k + 1] - arc[k], 1e-9f);
        return Vec3(points[k] + (points[k + 1] - points[k]) * ((a - arc[k]) / len));
    };

    const auto base = static_cast<std::uint32_t>(mesh_.positions.size());
    auto addVertex = [&](const Vec3& p, float a) {
        mesh_.positions.push_back(p);
        weights_.addRow(weightsAt(a));
    };
    const float a0 = std::clamp(spec.startInset, 0.0f, total), a1 = std::max(a0, total - spec.endInset);
    addVertex(centerAt(a0), a0);  // start pole
    const int rings = std::max(spec.rings, 2);
    const int sides = std::max(spec.sides, 3);
    for (int r = 1; r < rings; ++r) {
        const float s = static_cast<float>(r) / rings;
        const float a = a0 + s * (a1 - a0);
        const Vec3 c = centerAt(a);
        const float radius = spec.radius(s);
        const Eigen::Vector2f scale = spec.sectionScale(s);
        for (int k = 0; k < sides; ++k) {
            const float theta = 2.0f * 3.14159265f * k / sides;
            addVertex(c + radius * (std::cos(theta) * scale.x() * u + std::sin(theta) * scale.y() * w), a);
        }
    }
    addVertex(centerAt(a1), a1);  // end pole
    const std::uint32_t endPole = static_cast<std::uint32_t>(mesh_.positions.size() - 1);
    auto ring = [&](int r, int k) { return base + 1 + static_cast<std::uint32_t>((r - 1) * sides + (k % sides)); };

    // Texture coordinates per corner: u around the tube (0 to 1, the seam where k wraps, so
    // the last column has u = 1 on its far side), v along it (s); a pole's corners sit in
    // the middle of their column.
    const auto uvBase = static_cast<std::uint32_t>(mesh_.uvs.size());
    for (int r = 1; r < rings; ++r)
        for (int k = 0; k <= sides; ++k) mesh_.uvs.emplace_back(float(k) / sides, float(r) / rings);
    for (int k = 0; k < sides; ++k) mesh_.uvs.emplace_back((k + 0.5f) / sides, 0.0f);
    for (int k = 0; k < sides; ++k) mesh_.uvs.emplace_back((k + 0.5f) / sides, 1.0f);
    auto uvRing = [&](int r, int k) { return uvBase + static_cast<std::uint32_t>((r - 1) * (sides + 1) + k); };
    auto uvPole = [&](bool end, int k) {
        return uvBase + static_cast<std::uint32_t>((rings - 1) * (sides + 1) + (end ? sides : 0) + k);
    };
    auto add = [&](Triangle t, Triangle uv) {
        mesh_.triangles.push_back(t);
        mesh_.uvTriangles.push_back(uv);
    };

    for (int k = 0; k < sides; ++k) add({base, ring(1, k + 1), ring(1, k)}, {uvPole(false, k), uvRing(1, k + 1), uvRing(1, k)});
    for (int r = 1; r + 1 < rings; ++r) {
        for (int k = 0; k < sides; ++k) {
            const auto a = ring(r, k), c = ring(r, k + 1), b = ring(r + 1, k), d = ring(r + 1, k + 1);
            add({a, c, b}, {uvRing(r, k), uvRing(r, k + 1), uvRing(r + 1, k)});
            add({c, d, b}, {uvRing(r, k + 1), uvRing(r + 1, k + 1), uvRing(r + 1, k)});
        }
    }
    for (int k = 0; k < sides; ++k)
        add({ring(rings - 1, k), ring(rings - 1, k + 1), endPole}, {uvRing(rings - 1, k), uvRing(rings - 1, k + 1), uvPole(true, k)});
}

}  // namespace marionette
