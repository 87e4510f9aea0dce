// The table of color modes, and the weight modes' colors and legends. A new mode: its
// functions (here or in a file of their own) and one line in kModes.
#include "render/color_modes.hpp"

#include <algorithm>
#include <cstdio>
#include <set>

#include "render/strain_colors.hpp"
#include "render/weight_colors.hpp"

namespace marionette::render {

namespace {

std::string jointLabel(const Character& c, int j) { return std::to_string(j) + " " + c.skeleton.joint(j).name; }

// The index of v's heaviest influence, or `end` when it has none.
std::uint32_t dominantEntry(const SkinWeights& w, int v) {
    const std::uint32_t begin = w.offsets[v], end = w.offsets[v + 1];
    std::uint32_t best = begin;
    for (std::uint32_t k = begin; k < end; ++k)
        if (w.weights[k] > w.weights[best]) best = k;
    return begin == end ? end : best;
}

// The joints some vertex has weight on (or is dominated by), in index order.
std::set<int> jointsInUse(const Character& c, bool dominantOnly) {
    const SkinWeights& w = c.weights;
    std::set<int> used;
    for (int v = 0; v < w.vertexCount(); ++v) {
        if (dominantOnly) {
            const std::uint32_t best = dominantEntry(w, v);
            if (best != w.offsets[v + 1]) used.insert(int(w.joints[best]));
        } else {
            for (std::uint32_t k = w.offsets[v]; k < w.offsets[v + 1]; ++k) used.insert(int(w.joints[k]));
        }
    }
    return used;
}

// out sized to the mesh and filled with the plain color; false when the weights do not fit it.
bool startColors(const ColorInput& in, std::vector<Vec3>& out) {
    out.assign(static_cast<std::size_t>(in.character.mesh.vertexCount()), in.plain);
    return in.character.weights.vertexCount() == in.character.mesh.vertexCount();
}

void plainColors(const ColorInput& in, std::vector<Vec3>& out) { startColors(in, out); }
Legend noLegend(const ColorInput&) { return {}; }

void jointHueColors(const ColorInput& in, std::vector<Vec3>& out) {
    if (!startColors(in, out)) return;
    const SkinWeights& w = in.character.weights;
    const int joints = in.character.skeleton.size();
    for (int v = 0; v < w.vertexCount(); ++v) {
        Vec3 sum = Vec3::Zero();
        float total = 0;
        for (std::uint32_t k = w.offsets[v]; k < w.offsets[v + 1]; ++k) {
            sum += w.weights[k] * jointColor(int(w.joints[k]), joints);
            total += w.weights[k];
        }
        if (total > 0) out[v] = sum / total;
    }
}

Legend jointHueLegend(const ColorInput& in, bool dominant) {
    Legend legend;
    legend.title = dominant ? "dominant joint" : "joint hues, blended by weight";
    for (int j : jointsInUse(in.character, dominant))
        legend.entries.push_back({jointLabel(in.character, j), jointColor(j, in.character.skeleton.size())});
    return legend;
}

void heatColors(const ColorInput& in, std::vector<Vec3>& out) {
    if (!startColors(in, out)) return;
    const SkinWeights& w = in.character.weights;
    for (int v = 0; v < w.vertexCount(); ++v)
        out[v] = heatColor(in.heatJoint >= 0 ? w.weight(v, std::uint32_t(in.heatJoint)) : 0.0f);
}

Legend heatLegend(const ColorInput& in) {
    Legend legend;
    const bool valid = in.heatJoint >= 0 && in.heatJoint < in.character.skeleton.size();
    legend.title = "weight of " + (valid ? jointLabel(in.character, in.heatJoint) : std::string("no joint"));
    legend.continuous = true;
    for (int i = 0; i <= 4; ++i) {
        char label[16];
        std::snprintf(label, sizeof label, "%.2f", i / 4.0);
        legend.entries.push_back({label, heatColor(i / 4.0f)});
    }
    return legend;
}

void dominantColors(const ColorInput& in, std::vector<Vec3>& out) {
    if (!startColors(in, out)) return;
    const SkinWeights& w = in.character.weights;
    for (int v = 0; v < w.vertexCount(); ++v) {
        const std::uint32_t best = dominantEntry(w, v);
        if (best != w.offsets[v + 1]) out[v] = jointColor(int(w.joints[best]), in.character.skeleton.size());
    }
}

void influenceColors(const ColorInput& in, std::vector<Vec3>& out) {
    if (!startColors(in, out)) return;
    const SkinWeights& w = in.character.weights;
    const int maxInfluences = std::max(w.maxInfluences(), 1);
    for (int v = 0; v < w.vertexCount(); ++v) out[v] = influenceCountColor(w.influenceCount(v), maxInfluences);
}

Legend influenceLegend(const ColorInput& in) {
    Legend legend;
    legend.title = "joints moving each vertex";
    const int maxCount = std::max(in.character.weights.maxInfluences(), 1);
    for (int k = 1; k <= maxCount; ++k) legend.entries.push_back({std::to_string(k), influenceCountColor(k, maxCount)});
    return legend;
}

const ColorModeInfo kModes[] = {
    {ColorMode::Plain, "plain", "Shaded", "the material's color", false, false, plainColors, noLegend},
    {ColorMode::JointHues, "joints", "Joint hues (weighted blend)", "a hue per joint, blended by weight", true, false,
     jointHueColors, [](const ColorInput& in) { return jointHueLegend(in, false); }},
    {ColorMode::WeightHeat, "heat", "Selected joint's weights (heat)", "one joint's weights as a heat map (--joint)",
     false, false, heatColors, heatLegend},
    {ColorMode::DominantJoint, "dominant", "Dominant joint", "the hue of each vertex's strongest joint", true, false,
     dominantColors, [](const ColorInput& in) { return jointHueLegend(in, true); }},
    {ColorMode::InfluenceCount, "influences", "Number of influences", "how many joints move each vertex", false, false,
     influenceColors, influenceLegend},
    {ColorMode::Strain, "strain", "Edge strain in the pose", "each vertex's edge-length strain in the pose, as a heat map",
     false, true, strainColors, strainLegend},
};

}  // namespace

std::span<const ColorModeInfo> colorModes() { return kModes; }

const ColorModeInfo& colorModeInfo(ColorMode mode) {
    for (const ColorModeInfo& m : kModes)
        if (m.mode == mode) return m;
    return kModes[0];
}

const ColorModeInfo* findColorMode(std::string_view id) {
    for (const ColorModeInfo& m : kModes)
        if (id == m.id) return &m;
    return nullptr;
}

std::vector<std::string> colorModeIds() {
    std::vector<std::string> ids;
    for (const ColorModeInfo& m : kModes) ids.emplace_back(m.id);
    return ids;
}

}  // namespace marionette::render
