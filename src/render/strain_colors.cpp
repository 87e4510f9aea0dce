#include "render/strain_colors.hpp"

#include <algorithm>
#include <cstdio>

#include "core/metrics/deformation_metrics.hpp"
#include "render/weight_colors.hpp"

namespace marionette::render {

void strainColors(const ColorInput& in, std::vector<Vec3>& out) {
    const Character& c = in.character;
    out.assign(static_cast<std::size_t>(c.mesh.vertexCount()), heatColor(0.0f));
    if (in.posedPositions.size() != c.mesh.positions.size()) return;  // no pose given: no strain
    thread_local std::vector<float> strain;
    metricsBasis(c)->vertexStrain(in.posedPositions, strain);
    for (std::size_t v = 0; v < out.size(); ++v) out[v] = heatColor(std::min(strain[v] / kStrainScale, 1.0f));
}

Legend strainLegend(const ColorInput&) {
    Legend legend;
    legend.title = "edge strain |l / rest - 1|";
    legend.continuous = true;
    for (int i = 0; i <= 4; ++i) {
        char label[16];
        std::snprintf(label, sizeof label, i == 4 ? "%.0f%%+" : "%.0f%%", 100.0 * kStrainScale * i / 4);
        legend.entries.push_back({label, heatColor(i / 4.0f)});
    }
    return legend;
}

}  // namespace marionette::render
