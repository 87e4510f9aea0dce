#include "core/weights/weight_agreement.hpp"

#include <cassert>
#include <cmath>
#include <map>

namespace marionette {

int dominantJoint(const SkinWeights& w, int v) {
    int best = -1;
    float bestWeight = 0.0f;
    for (auto i = w.offsets[v]; i < w.offsets[v + 1]; ++i)
        if (best < 0 || w.weights[i] > bestWeight) best = static_cast<int>(w.joints[i]), bestWeight = w.weights[i];
    return best;
}

WeightAgreement compareWeights(const SkinWeights& a, const SkinWeights& b) {
    assert(a.vertexCount() == b.vertexCount());
    WeightAgreement r;
    const int n = a.vertexCount();
    if (n == 0) return r;
    int agree = 0;
    double distance = 0.0;
    std::map<std::uint32_t, float> diff;
    for (int v = 0; v < n; ++v) {
        agree += dominantJoint(a, v) == dominantJoint(b, v);
        diff.clear();
        for (auto i = a.offsets[v]; i < a.offsets[v + 1]; ++i) diff[a.joints[i]] += a.weights[i];
        for (auto i = b.offsets[v]; i < b.offsets[v + 1]; ++i) diff[b.joints[i]] -= b.weights[i];
        double l1 = 0.0;
        for (const auto& [j, d] : diff) l1 += std::abs(d);
        distance += 0.5 * l1;
    }
    r.dominantJointAgreement = static_cast<float>(agree) / n;
    r.meanRowDistance = static_cast<float>(distance / n);
    return r;
}

}  // namespace marionette
