// Puts a Legend beside a rendered image: a panel on the right with the title, a swatch per
// entry (a color ramp for a continuous legend) and its label, so it never covers the
// character. Used by `marionette render`, which has no UI toolkit; the viewer draws the same
// Legend with ImGui.
#pragma once

#include <string>

#include "render/image.hpp"
#include "render/legend.hpp"

namespace marionette::render {

// The image widened by the legend's panel (in `panelColor`), text scaled with the image
// height (1x up to 500 pixels, 2x up to 1000, ...) but smaller, down to 1x, while the panel
// would be wider than maxPanelWidth; entries wrapped into more columns when one is not tall
// enough. An empty legend gives the image unchanged.
Image withLegend(const Image& image, const Legend& legend, const Vec3& panelColor, int maxPanelWidth = 1 << 30);

// How much wider withLegend makes an image `imageHeight` pixels tall (0 for an empty legend),
// so that a caller can render the picture narrower and keep the size it was asked for. May
// exceed maxPanelWidth when even 1x text does not fit.
int legendPanelWidth(const Legend& legend, int imageHeight, int maxPanelWidth = 1 << 30);

// Writes `text` with its top-left corner at (x, y) on a translucent dark box, at twice
// the legend's image-dependent scale (a caption like "LBS" over a split view).
void drawCaption(Image& image, int x, int y, const std::string& text);

}  // namespace marionette::render
