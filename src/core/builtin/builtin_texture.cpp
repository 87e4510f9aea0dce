#include "core/builtin/builtin_texture.hpp"

#include <algorithm>
#include <cmath>

namespace marionette {

namespace {

// An 8 x 8 check of two warm cloth colors, with darker stitches along the cells' edges and
// a light weave, so the texture reads at a glance on a lit, turning character.
std::shared_ptr<const TextureImage> makeClothTexture() {
    auto image = std::make_shared<TextureImage>();
    image->source = "built-in cloth texture";
    const int size = 256, cell = size / 8;
    image->width = image->height = size;
    image->rgba.resize(std::size_t(size) * size * 4);
    const Vec3 light(0.93f, 0.86f, 0.72f), dark(0.78f, 0.42f, 0.30f), stitch(0.35f, 0.22f, 0.16f);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const int cx = x / cell, cy = y / cell, ix = x % cell, iy = y % cell;
            Vec3 c = (cx + cy) % 2 == 0 ? light : dark;
            // A dashed stitch two pixels inside each cell's left and bottom edges.
            const bool dashX = (iy / 3) % 2 == 0, dashY = (ix / 3) % 2 == 0;
            if ((ix == 2 && dashX) || (iy == 2 && dashY)) c = 0.55f * c + 0.45f * stitch;
            // The weave: a faint diagonal ripple.
            c *= 0.94f + 0.06f * float(std::sin(0.8 * (x + y)) * std::sin(0.8 * (x - y)));
            std::uint8_t* p = &image->rgba[(std::size_t(y) * size + x) * 4];
            for (int k = 0; k < 3; ++k) p[k] = std::uint8_t(std::lround(std::clamp(c[k], 0.0f, 1.0f) * 255.0f));
            p[3] = 255;
        }
    return image;
}

}  // namespace

std::shared_ptr<const TextureImage> builtinClothTexture() {
    static const std::shared_ptr<const TextureImage> texture = makeClothTexture();
    return texture;
}

Material builtinMaterial(const std::string& character) {
    Material m;
    m.name = character + " cloth";
    m.baseColorTexture = builtinClothTexture();
    if (character == "dog") m.baseColor = Vec4(0.85f, 0.75f, 0.62f, 1.0f);
    else if (character == "lamp") m.baseColor = Vec4(0.70f, 0.78f, 0.86f, 1.0f);
    return m;
}

}  // namespace marionette
