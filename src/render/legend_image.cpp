#include "render/legend_image.hpp"

#include <algorithm>
#include <string>
#include <vector>

// stb_easy_font is header-only with static functions: it turns text into axis-aligned quads.
#include <stb_easy_font.h>

namespace marionette::render {

namespace {
struct Rgb {
    std::uint8_t r, g, b;
};

Rgb toRgb(const Vec3& c) {
    auto channel = [](float f) { return std::uint8_t(std::clamp(f, 0.0f, 1.0f) * 255.0f + 0.5f); };
    return {channel(c.x()), channel(c.y()), channel(c.z())};
}

// Blends `color` over the pixels of [x0, x1) x [y0, y1), clipped to the image.
void fillRect(Image& image, int x0, int y0, int x1, int y1, Rgb color, float alpha = 1.0f) {
    x0 = std::max(x0, 0), y0 = std::max(y0, 0);
    x1 = std::min(x1, image.width), y1 = std::min(y1, image.height);
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            std::uint8_t* p = image.pixel(x, y);
            p[0] = std::uint8_t(p[0] + (color.r - p[0]) * alpha);
            p[1] = std::uint8_t(p[1] + (color.g - p[1]) * alpha);
            p[2] = std::uint8_t(p[2] + (color.b - p[2]) * alpha);
            p[3] = 255;
        }
}

int textWidth(const std::string& text, int scale) {
    return stb_easy_font_width(const_cast<char*>(text.c_str())) * scale;
}

void drawText(Image& image, int x, int y, const std::string& text, int scale, Rgb color) {
    struct Vertex {
        float x, y, z;
        unsigned char rgba[4];
    };
    std::vector<Vertex> quads(text.size() * 70 + 64);  // stb's own bound: ~270 bytes a character
    unsigned char white[4] = {255, 255, 255, 255};
    const int count = stb_easy_font_print(0, 0, const_cast<char*>(text.c_str()), white, quads.data(),
                                          int(quads.size() * sizeof(Vertex)));
    for (int q = 0; q < count; ++q) {
        const Vertex& a = quads[std::size_t(q) * 4];
        const Vertex& c = quads[std::size_t(q) * 4 + 2];
        fillRect(image, x + int(a.x * scale), y + int(a.y * scale), x + int(c.x * scale), y + int(c.y * scale), color);
    }
}

int textScaleFor(int height) { return std::max(1, (height + 499) / 500); }
int textScale(const Image& image) { return textScaleFor(image.height); }
}  // namespace

void drawCaption(Image& image, int x, int y, const std::string& text) {
    const int scale = 2 * textScale(image), pad = 4 * scale;
    fillRect(image, x, y, x + textWidth(text, scale) + 2 * pad, y + 12 * scale + 2 * pad, {20, 22, 26}, 0.72f);
    drawText(image, x + pad, y + pad + scale, text, scale, {235, 235, 235});
}

namespace {
// Where the panel's parts go for an image `height` pixels tall.
struct PanelLayout {
    int scale, line, swatch, pad, gap, top, perColumn, columnWidth, width;
};

PanelLayout panelLayoutAt(const Legend& legend, int height, int scale) {
    PanelLayout l;
    l.scale = scale;
    l.line = 12 * l.scale, l.swatch = 10 * l.scale, l.pad = 8 * l.scale, l.gap = 4 * l.scale;
    const int rows = int(legend.entries.size());
    l.top = l.pad + l.line + l.gap;
    l.perColumn = legend.continuous ? rows : std::max(1, std::min(rows, (height - l.top - l.pad) / l.line));
    const int columns = (rows + l.perColumn - 1) / l.perColumn;
    int labelWidth = 0;
    for (const auto& e : legend.entries) labelWidth = std::max(labelWidth, textWidth(e.label, l.scale));
    l.columnWidth = l.swatch + l.gap + labelWidth + l.pad;
    l.width = std::max(l.pad + columns * l.columnWidth, 2 * l.pad + textWidth(legend.title, l.scale));
    return l;
}

// The text scale that goes with the height, smaller (down to 1x) while the panel is wider than maxWidth.
PanelLayout panelLayout(const Legend& legend, int height, int maxWidth) {
    for (int scale = textScaleFor(height);; --scale) {
        const PanelLayout l = panelLayoutAt(legend, height, scale);
        if (scale == 1 || l.width <= maxWidth) return l;
    }
}
}  // namespace

int legendPanelWidth(const Legend& legend, int imageHeight, int maxPanelWidth) {
    if (legend.empty() || imageHeight <= 0) return 0;
    return panelLayout(legend, imageHeight, maxPanelWidth).width;
}

Image withLegend(const Image& image, const Legend& legend, const Vec3& panelColor, int maxPanelWidth) {
    if (legend.empty() || image.width <= 0 || image.height <= 0) return image;
    const PanelLayout l = panelLayout(legend, image.height, maxPanelWidth);
    const int scale = l.scale, line = l.line, swatch = l.swatch, pad = l.pad, gap = l.gap, top = l.top;
    const int perColumn = l.perColumn, columnWidth = l.columnWidth, panelWidth = l.width;
    const int rows = int(legend.entries.size());
    const Rgb text{235, 235, 235};

    Image out(image.width + panelWidth, image.height);
    for (int y = 0; y < image.height; ++y)
        std::copy_n(image.pixel(0, y), std::size_t(image.width) * 4, out.pixel(0, y));
    const int x0 = image.width;
    fillRect(out, x0, 0, out.width, out.height, toRgb(panelColor));
    drawText(out, x0 + pad, pad, legend.title, scale, text);

    if (legend.continuous) {
        // A vertical ramp through the stops, first entry on top, the stop labels beside it.
        const int n = rows;
        const int height = (n - 1) * line;
        for (int y = 0; y <= height; ++y) {
            const float t = height > 0 ? float(y) / float(height) * float(n - 1) : 0.0f;
            const int i = std::min(int(t), std::max(n - 2, 0));
            const float f = n > 1 ? t - float(i) : 0.0f;
            const Vec3 c = n > 1 ? Vec3((1 - f) * legend.entries[i].color + f * legend.entries[std::size_t(i) + 1].color)
                                 : legend.entries[0].color;
            const int yy = top + swatch / 2 + y;
            fillRect(out, x0 + pad, yy, x0 + pad + swatch, yy + 1, toRgb(c));
        }
        for (int i = 0; i < n; ++i)
            drawText(out, x0 + pad + swatch + gap, top + i * line + 1, legend.entries[i].label, scale, text);
        return out;
    }
    for (int i = 0; i < rows; ++i) {
        const int x = x0 + pad + (i / perColumn) * columnWidth, y = top + (i % perColumn) * line;
        fillRect(out, x, y, x + swatch, y + swatch, toRgb(legend.entries[i].color));
        drawText(out, x + swatch + gap, y + 1, legend.entries[i].label, scale, text);
    }
    return out;
}

}  // namespace marionette::render
