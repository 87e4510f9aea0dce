#include "render/legend.hpp"

#include <algorithm>
#include <cstdio>
#include <set>

#include "render/weight_colors.hpp"

namespace marionette::render {

namespace {
std::string jointLabel(const Character& c, int j) {
    return std::to_string(j) + " " + c.skeleton.joint(j).name;
}

// The joints some vertex has weight on (or is dominated by), in index order.
std::set<int> jointsInUse(const Character& c, bool dominantOnly) {
    const SkinWeights& w = c.weights;
    std::set<int> used;
    for (int v = 0; v < w.vertexCount(); ++v) {
        const std::uint32_t begin = w.offsets[v], end = w.offsets[v + 1];
        if (begin == end) continue;
        if (dominantOnly) {
            std::uint32_t best = begin;
            for (std::uint32_t k = begin; k < end; ++k)
                if (w.weights[k] > w.weights[best]) best = k;
            used.insert(int(w.joints[best]));
        } else {
            for (std::uint32_t k = begin; k < end; ++k) used.insert(int(w.joints[k]));
        }
    }
    return used;
}
}  // namespace

Legend legendFor(const Character& c, ColorMode mode, int heatJoint) {
    Legend legend;
    const int joints = c.skeleton.size();
    switch (mode) {
        case ColorMode::Plain: break;
        case ColorMode::JointHues:
        case ColorMode::DominantJoint: {
            legend.title = mode == ColorMode::JointHues ? "joint hues, blended by weight" : "dominant joint";
            for (int j : jointsInUse(c, mode == ColorMode::DominantJoint))
                legend.entries.push_back({jointLabel(c, j), jointColor(j, joints)});
            break;
        }
        case ColorMode::WeightHeat: {
            const bool valid = heatJoint >= 0 && heatJoint < joints;
            legend.title = "weight of " + (valid ? jointLabel(c, heatJoint) : std::string("no joint"));
            legend.continuous = true;
            for (int i = 0; i <= 4; ++i) {
                char label[16];
                std::snprintf(label, sizeof label, "%.2f", i / 4.0);
                legend.entries.push_back({label, heatColor(i / 4.0f)});
            }
            break;
        }
        case ColorMode::InfluenceCount: {
            legend.title = "joints moving each vertex";
            const int maxCount = std::max(c.weights.maxInfluences(), 1);
            for (int k = 1; k <= maxCount; ++k)
                legend.entries.push_back({std::to_string(k), influenceCountColor(k, maxCount)});
            break;
        }
    }
    return legend;
}

}  // namespace marionette::render
