#include "core/rig/skin_weights.hpp"

#include <algorithm>
#include <limits>

namespace marionette {

int SkinWeights::maxInfluences() const {
    int m = 0;
    for (int v = 0; v < vertexCount(); ++v) m = std::max(m, influenceCount(v));
    return m;
}

float SkinWeights::rowSum(int v) const {
    // In double: two weights near the float limit (3e38) must not add up to infinity.
    double s = 0.0;
    for (auto i = offsets[v]; i < offsets[v + 1]; ++i) s += weights[i];
    return static_cast<float>(s);
}

void SkinWeights::addRow(const std::vector<std::pair<std::uint32_t, float>>& row) {
    auto sorted = row;
    std::sort(sorted.begin(), sorted.end());
    for (const auto& [j, w] : sorted) {
        if (w == 0.0f) continue;
        joints.push_back(j);
        weights.push_back(w);
    }
    offsets.push_back(static_cast<std::uint32_t>(joints.size()));
}

float SkinWeights::weight(int v, std::uint32_t joint) const {
    for (auto i = offsets[v]; i < offsets[v + 1]; ++i)
        if (joints[i] == joint) return weights[i];
    return 0.0f;
}

NormalizeReport normalizeRows(SkinWeights& w, std::uint32_t fallbackJoint) {
    NormalizeReport report;
    report.minSum = std::numeric_limits<float>::infinity();
    report.maxSum = -std::numeric_limits<float>::infinity();
    // The usual case, every row with a positive sum, keeps the layout: divide in place,
    // without a second set of arrays (loading a character spent 4% of its time copying).
    // The sums are in double, as below; a row without weight needs the rebuild.
    auto rowSumOf = [&w](int v) {
        double sum = 0.0;
        for (auto i = w.offsets[v]; i < w.offsets[v + 1]; ++i) sum += w.weights[i];
        return sum;
    };
    bool allPositive = w.vertexCount() > 0;
    for (int v = 0; v < w.vertexCount() && allPositive; ++v) allPositive = rowSumOf(v) > 0.0;
    if (allPositive) {
        for (int v = 0; v < w.vertexCount(); ++v) {
            const double sum = rowSumOf(v);
            report.minSum = std::min(report.minSum, static_cast<float>(sum));
            report.maxSum = std::max(report.maxSum, static_cast<float>(sum));
            for (auto i = w.offsets[v]; i < w.offsets[v + 1]; ++i) w.weights[i] = static_cast<float>(w.weights[i] / sum);
        }
        return report;
    }
    SkinWeights out;
    out.offsets.reserve(w.offsets.size());
    out.joints.reserve(w.joints.size());
    out.weights.reserve(w.weights.size());
    for (int v = 0; v < w.vertexCount(); ++v) {
        // Summed and divided in double: a float sum of weights near 3e38 overflows to
        // infinity, and dividing by it would zero the whole row (the vertex would collapse).
        const double sum = rowSumOf(v);
        report.minSum = std::min(report.minSum, static_cast<float>(sum));
        report.maxSum = std::max(report.maxSum, static_cast<float>(sum));
        if (!(sum > 0.0)) {
            if (report.zeroRows++ == 0) report.firstZeroRow = v;
            out.joints.push_back(fallbackJoint);
            out.weights.push_back(1.0f);
        } else {
            for (auto i = w.offsets[v]; i < w.offsets[v + 1]; ++i) {
                out.joints.push_back(w.joints[i]);
                out.weights.push_back(static_cast<float>(w.weights[i] / sum));
            }
        }
        out.offsets.push_back(static_cast<std::uint32_t>(out.joints.size()));
    }
    if (w.vertexCount() == 0) report.minSum = report.maxSum = 0.0f;
    w = std::move(out);
    return report;
}

}  // namespace marionette
