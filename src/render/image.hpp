// An RGBA8 image read back from a framebuffer, and writing it as PNG or JPEG.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/math.hpp"

namespace marionette::render {

struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  // rows top to bottom, 4 bytes a pixel

    Image() = default;
    Image(int w, int h) : width(w), height(h), rgba(std::size_t(w) * h * 4, 0) {}
    // (x, y) with y = 0 the top row.
    std::uint8_t* pixel(int x, int y) { return &rgba[(std::size_t(y) * width + x) * 4]; }
    const std::uint8_t* pixel(int x, int y) const { return &rgba[(std::size_t(y) * width + x) * 4]; }
    // The pixel as RGB in 0..1.
    Vec3 color(int x, int y) const;
};

// Reads a rectangle of the currently bound read framebuffer (origin bottom left, as GL) into
// a top-down image.
Image readPixels(int x, int y, int width, int height);

// Writes PNG or JPEG (chosen by the extension: .png, .jpg, .jpeg; case-insensitive) through
// writeFileAtomically. Throws std::runtime_error for another extension or a failed write.
void writeImage(const std::string& path, const Image& image, int jpegQuality = 92);
// True when writeImage knows the path's extension.
bool isSupportedImagePath(const std::string& path);

}  // namespace marionette::render
