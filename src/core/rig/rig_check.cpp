#include "core/rig/rig_check.hpp"

#include <cmath>
#include <cstdio>
#include <map>

#include "core/weights/weld.hpp"

namespace marionette {

namespace {

constexpr float kDuplicateFraction = 1e-6f;       // of the mesh's diagonal
constexpr double kDegenerateAreaFraction = 1e-14;  // of the diagonal squared
constexpr float kParallelToZ = 0.9999f;            // |cos| between a bone and z: within 0.81 degrees
constexpr float kTearingDistance = 0.01f;          // half the L1 distance between duplicates' rows

std::string format(const char* fmt, double x) {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, x);
    return buf;
}

// "1 row", "2 rows": counts in findings read as English.
std::string counted(int n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); }

std::string vertexLine(const CharacterSources& n, int v) { return n.weights + ":" + std::to_string(v + 1); }

std::string jointName(const Skeleton& s, int j) { return "joint " + std::to_string(j) + " '" + s.joint(j).name + "'"; }

// Counts one kind of finding and remembers the first instance (vertices and triangles are
// numbered from 1, as lines of the .attach and records of the .obj).
struct Tally {
    int count = 0;
    int first = -1;
    std::string detail;
    void add(int index, const std::string& d) {
        if (count++ == 0) first = index, detail = d;
    }
};

void checkWeights(const Character& c, const RigCheckOptions& o, const CharacterSources& n, std::vector<RigFinding>& out) {
    const SkinWeights& w = c.weights;
    Tally badSum, negative, empty, crowded;
    std::vector<char> followed(c.skeleton.size(), 0);
    for (int v = 0; v < w.vertexCount(); ++v) {
        float sum = 0.0f;
        bool any = false;
        for (auto i = w.offsets[v]; i < w.offsets[v + 1]; ++i) {
            const float x = w.weights[i];
            if (!std::isfinite(x) || x < 0.0f)
                negative.add(v, "vertex " + std::to_string(v + 1) + " has " + format("%g", x) + " for " + jointName(c.skeleton, static_cast<int>(w.joints[i])));
            if (x > 0.0f) any = true, followed[w.joints[i]] = 1;
            sum += x;
        }
        if (!any) empty.add(v, "vertex " + std::to_string(v + 1));
        else if (!(std::abs(sum - 1.0f) <= o.sumTolerance)) badSum.add(v, "vertex " + std::to_string(v + 1) + " sums to " + format("%.6g", sum));
        if (w.influenceCount(v) > o.maxInfluences) crowded.add(v, "vertex " + std::to_string(v + 1) + " has " + std::to_string(w.influenceCount(v)));
    }
    auto report = [&](Severity s, const Tally& t, const char* one, const char* many, const std::string& what) {
        if (t.count > 0)
            out.push_back({s, vertexLine(n, t.first) + ": " + counted(t.count, one, many) + what + " (first: " + t.detail + ")"});
    };
    report(Severity::Serious, badSum, "row does", "rows do", " not sum to 1 within " + format("%g", o.sumTolerance));
    report(Severity::Serious, negative, "negative or non-finite weight", "negative or non-finite weights", "");
    report(Severity::Serious, empty, "vertex has", "vertices have", " no weight");
    report(Severity::Warning, crowded, "vertex has", "vertices have", " more than " + std::to_string(o.maxInfluences) + " influences");

    // A leaf no vertex follows is usually an end marker (a fingertip): a note, not a warning.
    std::string inner, leaves;
    int innerCount = 0, leafCount = 0;
    for (int j = 0; j < c.skeleton.size(); ++j) {
        if (j == c.skeleton.root() || followed[j]) continue;
        if (c.skeleton.children(j).empty()) leaves += (leafCount++ ? ", " : "") + jointName(c.skeleton, j);
        else inner += (innerCount++ ? ", " : "") + jointName(c.skeleton, j);
    }
    if (innerCount > 0)
        out.push_back({Severity::Warning, n.weights + ": " + counted(innerCount, "joint moves", "joints move") + " no vertex: " + inner});
    if (leafCount == 1)
        out.push_back({Severity::Note, n.weights + ": " + leaves + ", an end joint, moves no vertex (usual for an end marker, such as a fingertip)"});
    else if (leafCount > 1)
        out.push_back({Severity::Note, n.weights + ": " + std::to_string(leafCount) +
                                           " end joints move no vertex (usual for end markers, such as fingertips): " + leaves});
}

void checkBones(const Character& c, const CharacterSources& n, std::vector<RigFinding>& out) {
    const Skeleton& s = c.skeleton;
    const float minLength = 1e-5f * std::max(s.restExtent(), 1e-6f);
    std::string zero, parallel;
    int zeroCount = 0, parallelCount = 0;
    for (int j = 0; j < s.size(); ++j) {
        const int p = s.joint(j).parent;
        if (p < 0) continue;
        const Vec3 d = s.restWorld(j).translation() - s.restWorld(p).translation();
        const std::string bone = jointName(s, p) + " -> " + jointName(s, j);
        if (d.norm() <= minLength) zero += (zeroCount++ ? ", " : "") + bone;
        else if (std::abs(d.normalized().z()) > kParallelToZ) parallel += (parallelCount++ ? ", " : "") + bone;
    }
    if (parallelCount > 0)
        out.push_back({Severity::Warning, n.skeleton + ": " + counted(parallelCount, "bone", "bones") + " nearly parallel to z (within " +
                                              format("%.2f", std::acos(kParallelToZ) * 180.0 / 3.14159265358979) +
                                              " degrees; the drawing frame z x bone is unstable there): " + parallel});
    if (zeroCount > 0)
        out.push_back({Severity::Note, n.skeleton + ": " + counted(zeroCount, "zero-length bone", "zero-length bones") + ": " + zero});
}

void checkMesh(const Character& c, const CharacterSources& n, std::vector<RigFinding>& out) {
    const Mesh& m = c.mesh;
    const Bounds b = boundsOf(m.positions);
    const float diagonal = std::max((b.max - b.min).norm(), 1e-12f);

    Tally degenerate;
    const double minArea = kDegenerateAreaFraction * static_cast<double>(diagonal) * diagonal;
    for (int t = 0; t < m.triangleCount(); ++t) {
        const auto& [a, bb, cc] = m.triangles[t];
        const double area =
            0.5 * (m.positions[bb] - m.positions[a]).cast<double>().cross((m.positions[cc] - m.positions[a]).cast<double>()).norm();
        if (a == bb || bb == cc || a == cc || !(area > minArea))
            degenerate.add(t, "triangle " + std::to_string(t + 1) + ": " + std::to_string(a + 1) + " " +
                                  std::to_string(bb + 1) + " " + std::to_string(cc + 1));
    }
    if (degenerate.count > 0)
        out.push_back({Severity::Warning, n.mesh + ": " + counted(degenerate.count, "degenerate triangle", "degenerate triangles") +
                                              ", with repeated corners or no area (first: " +
                                              degenerate.detail + ")"});

    const Welding weld = weldVertices(m.positions, kDuplicateFraction * diagonal);
    if (weld.duplicates() == 0) return;
    std::vector<int> firstOf(weld.positions.size(), -1);
    Tally tearing;
    std::map<std::uint32_t, float> diff;
    const SkinWeights& w = c.weights;
    for (int v = 0; v < m.vertexCount(); ++v) {
        int& first = firstOf[weld.welded[v]];
        if (first < 0) {
            first = v;
            continue;
        }
        if (w.vertexCount() != m.vertexCount()) continue;
        diff.clear();
        for (auto i = w.offsets[v]; i < w.offsets[v + 1]; ++i) diff[w.joints[i]] += w.weights[i];
        for (auto i = w.offsets[first]; i < w.offsets[first + 1]; ++i) diff[w.joints[i]] -= w.weights[i];
        float distance = 0.0f;
        for (const auto& [j, d] : diff) distance += 0.5f * std::abs(d);
        if (distance > kTearingDistance)
            tearing.add(v, "vertex " + std::to_string(v + 1) + " and vertex " + std::to_string(first + 1));
    }
    if (tearing.count > 0)
        out.push_back({Severity::Serious, n.mesh + ": " +
                                              counted(tearing.count, "duplicate vertex has other weights than its twin",
                                                      "duplicate vertices have other weights than their twins") +
                                              ", so the mesh tears there when posed (first: " + tearing.detail + ")"});
    if (weld.duplicates() > tearing.count)
        out.push_back({Severity::Note, n.mesh + ": " +
                                           counted(weld.duplicates() - tearing.count, "duplicate vertex shares its twin's",
                                                   "duplicate vertices share their twins'") +
                                           " position and weights (a seam; harmless)"});
}

}  // namespace

std::vector<RigFinding> checkRig(const Character& c, const RigCheckOptions& options) {
    CharacterSources names = c.sources;
    if (names.skeleton.empty()) names.skeleton = "skeleton";
    if (names.mesh.empty()) names.mesh = "mesh";
    if (names.weights.empty()) names.weights = "weights";
    std::vector<RigFinding> out;
    checkWeights(c, options, names, out);
    checkBones(c, names, out);
    checkMesh(c, names, out);
    return out;
}

int countSeverity(const std::vector<RigFinding>& findings, Severity s) {
    int n = 0;
    for (const auto& f : findings) n += f.severity == s;
    return n;
}

}  // namespace marionette
