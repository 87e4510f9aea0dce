// Line plots as PNG files, drawn by PLplot (Debian's libplplot, with its cairo driver for
// anti-aliased lines and text where it is installed) into memory and written atomically:
// `marionette sweep`'s pictures.
#pragma once

#include <string>
#include <vector>

namespace marionette::cli {

struct PlotSeries {
    std::string label;
    unsigned char rgb[3] = {0, 0, 0};
    int lineStyle = 1;  // PLplot's: 1 solid, 2.. dashes and dots
    std::vector<double> x, y;
};

struct PlotPanel {
    std::string yLabel;
    std::vector<PlotSeries> series;
};

struct PlotSpec {
    std::string title, subtitle, xLabel;  // the subtitle: a line under the title, smaller
    std::vector<PlotPanel> panels;  // stacked top to bottom, sharing the x axis
    int width = 1000, height = 800;
};

// Throws std::runtime_error when PLplot has no raster device or the file cannot be written.
void writePlotPng(const std::string& path, const PlotSpec& spec);

}  // namespace marionette::cli
