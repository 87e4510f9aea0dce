#include "core/metrics/deformation_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace marionette {

namespace {

double triangleArea(std::span<const Vec3> p, const Triangle& t) {
    const Eigen::Vector3d a = p[t[0]].cast<double>(), b = p[t[1]].cast<double>(), c = p[t[2]].cast<double>();
    return 0.5 * (b - a).cross(c - a).norm();
}

// max, mean and 95th percentile of `values` (reordered).
Spread spreadOf(std::vector<double>& values) {
    Spread s;
    if (values.empty()) return s;
    double sum = 0;
    for (double v : values) {
        s.max = std::max(s.max, v);
        sum += v;
    }
    s.mean = sum / static_cast<double>(values.size());
    const auto k = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(values.size()))) - 1;
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
    s.p95 = values[k];
    return s;
}

int heaviestJoint(const SkinWeights& w, int v) {
    int best = -1;
    float weight = 0;
    for (auto i = w.offsets[v]; i < w.offsets[v + 1]; ++i)
        if (w.weights[i] > weight) weight = w.weights[i], best = static_cast<int>(w.joints[i]);
    return best;
}

}  // namespace

MetricsBasis::MetricsBasis(const Character& c) : character_(c) {
    const Mesh& mesh = c.mesh;
    parts_ = findMeshParts(mesh);
    restVolume_ = closedVolume(mesh.positions, mesh.triangles, parts_);

    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
    edges.reserve(3 * mesh.triangles.size());
    for (const Triangle& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = t[k], b = t[(k + 1) % 3];
            if (a != b) edges.emplace_back(std::min(a, b), std::max(a, b));
        }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    for (const auto& [a, b] : edges) {
        const float len = (mesh.positions[a] - mesh.positions[b]).norm();
        if (len > 0.0f) edges_.emplace_back(a, b), restLength_.push_back(len);  // a zero-length edge has no strain
    }
    restArea_.resize(mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        restArea_[t] = static_cast<float>(triangleArea(mesh.positions, mesh.triangles[t]));

    const int n = mesh.vertexCount();
    dominant_.assign(static_cast<std::size_t>(n), -1);
    if (c.weights.vertexCount() == n)
        for (int v = 0; v < n; ++v) dominant_[v] = heaviestJoint(c.weights, v);
    // Each triangle to the dominant joint of two or three of its corners, or of the three
    // different ones, the heaviest over the corners.
    std::map<int, std::size_t> regionOf;
    auto regionFor = [&](int joint) -> Region& {
        const auto [it, added] = regionOf.try_emplace(joint, regions_.size());
        if (added) regions_.push_back(Region{joint, {}, {}, {}, 0.0});
        return regions_[it->second];
    };
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const Triangle& tri = mesh.triangles[t];
        const int d0 = dominant_[tri[0]], d1 = dominant_[tri[1]], d2 = dominant_[tri[2]];
        int joint = d0 == d1 || d0 == d2 ? d0 : d1 == d2 ? d1 : -1;
        if (joint < 0) {
            float best = -1;
            for (int d : {d0, d1, d2}) {
                if (d < 0) continue;
                float sum = 0;
                for (std::uint32_t v : tri) sum += c.weights.weight(int(v), std::uint32_t(d));
                if (sum > best) best = sum, joint = d;
            }
        }
        if (joint >= 0) regionFor(joint).triangles.push_back(static_cast<std::uint32_t>(t));
    }
    std::sort(regions_.begin(), regions_.end(), [](const Region& a, const Region& b) { return a.joint < b.joint; });

    // Each region's cuts: its directed edges (over welded vertices, so a seam is no cut)
    // whose reverse it lacks, grouped by the vertices they share.
    const std::vector<std::uint32_t>& welded = parts_.welded;
    for (Region& region : regions_) {
        using Edge = std::pair<std::uint32_t, std::uint32_t>;
        std::vector<std::pair<std::uint64_t, Edge>> edges;  // welded (a, b) -> original (a, b)
        for (std::uint32_t t : region.triangles)
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
                edges.push_back({std::uint64_t(welded[a]) << 32 | welded[b], {a, b}});
            }
        std::sort(edges.begin(), edges.end());
        std::vector<Edge> boundary;
        for (const auto& [key, edge] : edges) {
            const std::uint64_t reverse = (key & 0xffffffffu) << 32 | key >> 32;
            const auto it = std::lower_bound(edges.begin(), edges.end(), std::make_pair(reverse, Edge{0, 0}));
            if (it == edges.end() || it->first != reverse) boundary.push_back(edge);
        }
        // Group the boundary edges by shared (welded) vertices.
        std::map<std::uint32_t, std::uint32_t> parent;
        auto find = [&](std::uint32_t x) {
            while (parent[x] != x) x = parent[x] = parent[parent[x]];
            return x;
        };
        for (const auto& [a, b] : boundary) parent.emplace(welded[a], welded[a]), parent.emplace(welded[b], welded[b]);
        for (const auto& [a, b] : boundary) parent[find(welded[a])] = find(welded[b]);
        std::map<std::uint32_t, std::size_t> cutOf;
        for (const auto& [a, b] : boundary) {
            const auto [it, added] = cutOf.try_emplace(find(welded[a]), region.cuts.size());
            if (added) region.cuts.emplace_back(), region.cutVertices.emplace_back();
            region.cuts[it->second].emplace_back(a, b);
        }
        for (std::size_t k = 0; k < region.cuts.size(); ++k) {
            std::map<std::uint32_t, std::uint32_t> one;  // welded -> one original vertex
            for (const auto& [a, b] : region.cuts[k]) one.emplace(welded[a], a), one.emplace(welded[b], b);
            for (const auto& [w, v] : one) region.cutVertices[k].push_back(v);
        }
        region.restVolume = regionVolume(mesh.positions, region);
    }
}

double MetricsBasis::regionVolume(std::span<const Vec3> p, const Region& region) const {
    // Relative to a point of the region, for precision; a closed surface's volume does not
    // depend on it.
    if (region.triangles.empty()) return 0;
    const Eigen::Vector3d o = p[character_.mesh.triangles[region.triangles[0]][0]].cast<double>();
    auto at = [&](std::uint32_t v) { return Eigen::Vector3d(p[v].cast<double>() - o); };
    double volume = 0;
    for (std::uint32_t t : region.triangles) {
        const Triangle& tri = character_.mesh.triangles[t];
        volume += at(tri[0]).dot(at(tri[1]).cross(at(tri[2])));
    }
    for (std::size_t k = 0; k < region.cuts.size(); ++k) {
        Eigen::Vector3d center = Eigen::Vector3d::Zero();
        for (std::uint32_t v : region.cutVertices[k]) center += at(v);
        center /= static_cast<double>(region.cutVertices[k].size());
        for (const auto& [a, b] : region.cuts[k]) volume += center.dot(at(b).cross(at(a)));
    }
    return volume / 6.0;
}

DeformationMetrics MetricsBasis::measure(std::span<const Vec3> posed, std::span<const Vec3> reference) const {
    const Mesh& mesh = character_.mesh;
    DeformationMetrics m;
    m.restVolume = restVolume_;
    m.volume = closedVolume(posed, mesh.triangles, parts_);

    for (const Region& region : regions_) m.regions.push_back({region.joint, region.restVolume, regionVolume(posed, region)});

    std::vector<double> values(edges_.size());
    for (std::size_t e = 0; e < edges_.size(); ++e)
        values[e] = std::abs((posed[edges_[e].first] - posed[edges_[e].second]).norm() / restLength_[e] - 1.0);
    m.strain = spreadOf(values);
    values.clear();
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        if (restArea_[t] > 0.0f) values.push_back(std::abs(triangleArea(posed, mesh.triangles[t]) / restArea_[t] - 1.0));
    m.areaChange = spreadOf(values);

    if (!reference.empty()) {
        double worst = 0;
        for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
            const Triangle& t = mesh.triangles[f];
            const Eigen::Vector3d n = (posed[t[1]] - posed[t[0]]).cross(posed[t[2]] - posed[t[0]]).cast<double>();
            const Eigen::Vector3d r =
                (reference[t[1]] - reference[t[0]]).cross(reference[t[2]] - reference[t[0]]).cast<double>();
            if (n.norm() <= 0 || r.norm() <= 0) continue;  // a collapsed face has no normal to compare
            const double angle = std::atan2(n.cross(r).norm(), n.dot(r));
            m.flippedFaces += n.dot(r) < 0;  // more than 90 degrees
            if (angle > worst) worst = angle, m.worstNormalFace = static_cast<int>(f);
        }
        m.maxNormalDeviationDegrees = worst * 180.0 / 3.14159265358979323846;
    }
    return m;
}

void MetricsBasis::vertexStrain(std::span<const Vec3> posed, std::vector<float>& out) const {
    const std::size_t n = character_.mesh.positions.size();
    out.assign(n, 0.0f);
    std::vector<int> count(n, 0);
    for (std::size_t e = 0; e < edges_.size(); ++e) {
        const auto [a, b] = edges_[e];
        const float s = std::abs((posed[a] - posed[b]).norm() / restLength_[e] - 1.0f);
        out[a] += s, out[b] += s;
        ++count[a], ++count[b];
    }
    for (std::size_t v = 0; v < n; ++v)
        if (count[v] > 0) out[v] /= static_cast<float>(count[v]);
}

MetricsBasis::Near MetricsBasis::measureNear(std::span<const Vec3> posed, const std::vector<int>& joints) const {
    auto among = [&](int j) { return std::find(joints.begin(), joints.end(), j) != joints.end(); };
    Near near;
    for (const Region& region : regions_)
        if (among(region.joint)) near.restVolume += region.restVolume, near.volume += regionVolume(posed, region);
    std::vector<double> values;
    for (std::size_t e = 0; e < edges_.size(); ++e) {
        const auto [a, b] = edges_[e];
        if (among(dominant_[a]) && among(dominant_[b]))
            values.push_back(std::abs((posed[a] - posed[b]).norm() / restLength_[e] - 1.0));
    }
    near.strain = spreadOf(values);
    return near;
}

std::shared_ptr<const MetricsBasis> metricsBasis(const Character& c) {
    return c.derived.get<MetricsBasis>("metrics basis", [&] { return std::make_shared<const MetricsBasis>(c); });
}

}  // namespace marionette
