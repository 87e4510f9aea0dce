#include "render/view_options.hpp"

#include <cstring>

namespace marionette::render {

namespace {
struct ColorModeName {
    ColorMode mode;
    const char* name;
};
constexpr ColorModeName kColorModeNames[] = {
    {ColorMode::Plain, "plain"},
    {ColorMode::JointHues, "joints"},
    {ColorMode::WeightHeat, "heat"},
    {ColorMode::DominantJoint, "dominant"},
    {ColorMode::InfluenceCount, "influences"},
};
}  // namespace

const char* colorModeName(ColorMode m) {
    for (const auto& entry : kColorModeNames)
        if (entry.mode == m) return entry.name;
    return "plain";
}

bool parseColorMode(const char* name, ColorMode& out) {
    for (const auto& entry : kColorModeNames) {
        if (std::strcmp(entry.name, name) == 0) {
            out = entry.mode;
            return true;
        }
    }
    return false;
}

int ViewOptions::effectiveHeatJoint() const {
    if (heatJoint >= 0) return heatJoint;
    return selectedJoints.empty() ? 0 : selectedJoints.front();
}

}  // namespace marionette::render
