#include "core/skinning/tube_rig.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace marionette {

namespace {

// The `influences` joints nearest to x along the chain, weighted by a Gaussian of their
// distance to each bone's middle, normalized.
std::vector<std::pair<std::uint32_t, float>> weightsAt(float x, const TubeRigSpec& s) {
    std::vector<std::pair<float, std::uint32_t>> byDistance;
    for (int j = 0; j < s.joints; ++j) byDistance.emplace_back(std::abs(x - (j + 0.5f) * s.boneLength), std::uint32_t(j));
    std::sort(byDistance.begin(), byDistance.end());
    const int k = std::clamp(s.influences, 1, s.joints);
    const float width = std::max(s.falloff, 1e-3f) * s.boneLength;
    std::vector<std::pair<std::uint32_t, float>> row;
    float sum = 0.0f;
    for (int i = 0; i < k; ++i) {
        // Relative to the nearest joint's term, so far from every middle nothing underflows.
        const float d = byDistance[i].first, d0 = byDistance[0].first;
        const float w = std::exp(-(d * d - d0 * d0) / (width * width));
        row.emplace_back(byDistance[i].second, w);
        sum += w;
    }
    for (auto& [j, w] : row) w /= sum;
    std::sort(row.begin(), row.end());
    return row;
}

}  // namespace

CharacterPtr makeTubeRig(const TubeRigSpec& spec) {
    TubeRigSpec s = spec;
    s.joints = std::max(s.joints, 1);
    s.rings = std::max(s.rings, 2);
    s.sides = std::max(s.sides, 3);
    auto c = std::make_shared<Character>();
    c->name = "tube rig";
    c->sources = {"built-in tube rig", "built-in tube rig", "built-in tube rig"};

    std::vector<Joint> joints(static_cast<std::size_t>(s.joints));
    for (int j = 0; j < s.joints; ++j) {
        joints[j].name = "joint" + std::to_string(j);
        joints[j].parent = j - 1;
        joints[j].rest.translation =
            j == 0 ? Vec3(0, s.jointOffset.x(), s.jointOffset.y()) : Vec3(s.boneLength, 0, 0);
    }
    c->skeleton = Skeleton::fromJoints(std::move(joints), "built-in tube rig");
    c->inverseBinds = inverseBindsFromRest(c->skeleton);

    const float length = s.joints * s.boneLength;
    Mesh& m = c->mesh;
    m.positions.reserve(static_cast<std::size_t>(s.rings) * s.sides + 2);
    for (int r = 0; r < s.rings; ++r) {
        const float x = length * r / (s.rings - 1);
        const auto row = weightsAt(x, s);
        for (int k = 0; k < s.sides; ++k) {
            const float a = 2.0f * 3.14159265f * k / s.sides;
            m.positions.emplace_back(x, s.radius * std::cos(a), s.radius * std::sin(a));
            c->weights.addRow(row);
        }
    }
    const auto start = static_cast<std::uint32_t>(m.positions.size());
    m.positions.emplace_back(0.0f, 0.0f, 0.0f);
    c->weights.addRow(weightsAt(0.0f, s));
    m.positions.emplace_back(length, 0.0f, 0.0f);
    c->weights.addRow(weightsAt(length, s));
    const std::uint32_t end = start + 1;

    auto at = [&](int r, int k) { return static_cast<std::uint32_t>(r * s.sides + (k % s.sides)); };
    // Around +x, the angle goes from +y to +z: (p(k+1) - p(k)) x (p(next ring) - p(k)) points out.
    for (int r = 0; r + 1 < s.rings; ++r)
        for (int k = 0; k < s.sides; ++k) {
            m.triangles.push_back({at(r, k), at(r, k + 1), at(r + 1, k)});
            m.triangles.push_back({at(r, k + 1), at(r + 1, k + 1), at(r + 1, k)});
        }
    for (int k = 0; k < s.sides; ++k) {
        m.triangles.push_back({start, at(0, k + 1), at(0, k)});
        m.triangles.push_back({end, at(s.rings - 1, k), at(s.rings - 1, k + 1)});
    }
    return c;
}

}  // namespace marionette
