#include "render/texture_cache.hpp"

#include <epoxy/gl.h>

namespace marionette::render {

TextureCache::~TextureCache() {
    for (auto& [image, entry] : entries_) glDeleteTextures(1, &entry.texture);
}

unsigned TextureCache::textureFor(const std::shared_ptr<const TextureImage>& image) {
    if (!image || image->width <= 0 || image->height <= 0 ||
        image->rgba.size() < std::size_t(image->width) * image->height * 4)
        return 0;
    for (auto it = entries_.begin(); it != entries_.end();) {
        if (it->second.owner.expired()) {
            glDeleteTextures(1, &it->second.texture);
            it = entries_.erase(it);
        } else {
            ++it;
        }
    }
    Entry& entry = entries_[image.get()];
    if (entry.texture) return entry.texture;
    entry.owner = image;
    glGenTextures(1, &entry.texture);
    glBindTexture(GL_TEXTURE_2D, entry.texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // Rows top to bottom, as the image holds them: texture row 0 (t = 0) is the image's top.
    glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, image->width, image->height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 image->rgba.data());
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glBindTexture(GL_TEXTURE_2D, 0);
    return entry.texture;
}

}  // namespace marionette::render
