// GL textures for the base color images of materials (internal to the renderer): one per
// TextureImage, made on first use and kept while the image lives (the weak pointer tells
// a dead image from a new one at the same address), shared by every character and
// material that uses the image. sRGB storage, so sampling returns linear color; mipmaps,
// trilinear filtering, repeat wrapping.
#pragma once

#include <map>
#include <memory>

#include "core/rig/material.hpp"

namespace marionette::render {

class TextureCache {
public:
    TextureCache() = default;
    ~TextureCache();
    TextureCache(const TextureCache&) = delete;
    TextureCache& operator=(const TextureCache&) = delete;

    // The GL texture name for the image (0 for null or an empty image).
    unsigned textureFor(const std::shared_ptr<const TextureImage>& image);
    int size() const { return static_cast<int>(entries_.size()); }

private:
    struct Entry {
        std::weak_ptr<const TextureImage> owner;
        unsigned texture = 0;
    };
    std::map<const TextureImage*, Entry> entries_;
};

}  // namespace marionette::render
