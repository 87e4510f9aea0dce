#include "core/weights/weight_agreement.hpp"

#include <algorithm>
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

namespace {

float topWeight(const SkinWeights& w, int v) {
    float top = 0.0f;
    for (auto i = w.offsets[v]; i < w.offsets[v + 1]; ++i) top = std::max(top, w.weights[i]);
    return top;
}

bool isTop(float weight, float top) { return top > 0.0f && weight >= top * (1.0f - kTopWeightTie); }

}  // namespace

bool dominantJointsAgree(const SkinWeights& a, const SkinWeights& b, int v) {
    const float topA = topWeight(a, v), topB = topWeight(b, v);
    // Both rows' joints ascend (SkinWeights keeps them so): walk them together.
    auto i = a.offsets[v], k = b.offsets[v];
    while (i < a.offsets[v + 1] && k < b.offsets[v + 1]) {
        if (a.joints[i] < b.joints[k]) ++i;
        else if (b.joints[k] < a.joints[i]) ++k;
        else {
            if (isTop(a.weights[i], topA) && isTop(b.weights[k], topB)) return true;
            ++i, ++k;
        }
    }
    return false;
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
        agree += dominantJointsAgree(a, b, v);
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
