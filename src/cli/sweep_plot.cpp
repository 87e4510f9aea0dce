#include "cli/sweep_plot.hpp"

#include <plplot.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "core/io/atomic_file.hpp"

// stb's PNG writer, private to this file (the renderer has its own copy).
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#include <stb_image_write.h>
#pragma GCC diagnostic pop

namespace marionette::cli {

namespace {

// PLplot's memory devices: cairo's (anti-aliased) when its driver is installed, else the
// plain one.
const char* memoryDevice() {
    const char* menuArray[128];
    const char* nameArray[128];
    const char** menus = menuArray;
    const char** names = nameArray;
    int count = 128;  // in: the arrays' room; out: the devices
    plgDevs(&menus, &names, &count);
    bool plain = false;
    for (int i = 0; i < count; ++i) {
        if (std::strcmp(names[i], "memcairo") == 0) return "memcairo";
        plain = plain || std::strcmp(names[i], "mem") == 0;
    }
    if (!plain) throw std::runtime_error("plot: PLplot has no memory device (install libplplot17 and plplot-driver-cairo)");
    return "mem";
}

// A range that holds every value and 0, with a margin.
void rangeOf(const PlotPanel& panel, double& lo, double& hi) {
    lo = 0, hi = 0;
    for (const PlotSeries& s : panel.series)
        for (double v : s.y)
            if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    const double pad = std::max(0.08 * (hi - lo), 1e-3);
    lo -= pad, hi += pad;
}

}  // namespace

void writePlotPng(const std::string& path, const PlotSpec& spec) {
    if (spec.panels.empty() || spec.width < 100 || spec.height < 100)
        throw std::runtime_error("plot: nothing to draw, or an image smaller than 100x100");
    const char* device = memoryDevice();
    std::vector<unsigned char> rgb(static_cast<std::size_t>(spec.width) * spec.height * 3, 255);
    plsdev(device);
    plscolbg(255, 255, 255);
    plsmem(spec.width, spec.height, rgb.data());
    plinit();
    pladv(0);
    plschr(0.0, 0.9);
    double x0 = INFINITY, x1 = -INFINITY;
    for (const PlotPanel& p : spec.panels)
        for (const PlotSeries& s : p.series)
            for (double x : s.x) x0 = std::min(x0, x), x1 = std::max(x1, x);
    if (!(x1 > x0)) x1 = x0 + 1;

    const int panels = static_cast<int>(spec.panels.size());
    const double top = 0.88, bottom = 0.09, gap = 0.07;
    const double height = (top - bottom - gap * (panels - 1)) / panels;
    for (int i = 0; i < panels; ++i) {
        const PlotPanel& panel = spec.panels[i];
        const double y1 = top - i * (height + gap), y0 = y1 - height;
        double lo, hi;
        rangeOf(panel, lo, hi);
        plvpor(0.09, 0.82, y0, y1);
        plwind(x0, x1, lo, hi);
        plscol0(1, 0, 0, 0);
        plscol0(2, 200, 200, 200);
        plcol0(2);
        plwidth(0.5);
        plbox("g", 0, 0, "g", 0, 0);  // the grid first, under everything
        plcol0(1);
        plwidth(1.0);
        plbox("bcnst", 0, 0, "bcnstv", 0, 0);
        pllab(i == panels - 1 ? spec.xLabel.c_str() : "", panel.yLabel.c_str(), "");
        if (i == 0) {
            plmtex("t", spec.subtitle.empty() ? 1.5 : 3.2, 0.5, 0.5, spec.title.c_str());
            if (!spec.subtitle.empty()) {
                plschr(0.0, 0.75);
                plmtex("t", 1.3, 0.5, 0.5, spec.subtitle.c_str());
                plschr(0.0, 0.9);
            }
        }
        // A zero line, darker than the grid.
        const double zx[2] = {x0, x1}, zy[2] = {0, 0};
        plscol0(3, 120, 120, 120);
        plcol0(3);
        plline(2, zx, zy);

        std::vector<PLINT> options, colors, styles;
        std::vector<PLFLT> widths;
        std::vector<const char*> labels;
        for (std::size_t k = 0; k < panel.series.size(); ++k) {
            const PlotSeries& s = panel.series[k];
            const int color = 4 + static_cast<int>(k);
            plscol0(color, s.rgb[0], s.rgb[1], s.rgb[2]);
            plcol0(color);
            pllsty(s.lineStyle);
            plwidth(2.0);
            plline(static_cast<PLINT>(std::min(s.x.size(), s.y.size())), s.x.data(), s.y.data());
            options.push_back(PL_LEGEND_LINE);
            colors.push_back(color);
            styles.push_back(s.lineStyle);
            widths.push_back(2.0);
            labels.push_back(s.label.c_str());
        }
        pllsty(1);
        plwidth(1.0);
        if (i == 0 && !labels.empty()) {  // one legend: every panel has the same series
            PLFLT legendWidth, legendHeight;
            const std::vector<PLINT> textColors(labels.size(), 1);
            pllegend(&legendWidth, &legendHeight, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
                     PL_POSITION_RIGHT | PL_POSITION_OUTSIDE, 0.02, 0.0, 0.08, 0, 1, 1, 0, 0,
                     static_cast<PLINT>(labels.size()), options.data(), 1.0, 0.9, 2.0, 0.0, textColors.data(),
                     labels.data(), nullptr, nullptr, nullptr, nullptr, colors.data(), styles.data(), widths.data(),
                     nullptr, nullptr, nullptr, nullptr);
        }
    }
    plend();

    std::string png;
    stbi_write_png_to_func(
        [](void* context, void* data, int size) {
            static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
        },
        &png, spec.width, spec.height, 3, rgb.data(), spec.width * 3);
    if (png.empty()) throw std::runtime_error(path + ": the PNG could not be encoded");
    writeFileAtomically(path, png);
}

}  // namespace marionette::cli
