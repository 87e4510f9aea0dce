// Images for textures, decoded in the core (no GL) with stb_image: PNG, JPEG, BMP, GIF,
// TGA and the other formats stb reads, always to RGBA8, rows top to bottom. The glTF
// writer encodes them back as PNG.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/rig/material.hpp"

namespace marionette {

// Decodes an encoded image. Throws InputError(source, 0, why) when stb cannot read it or
// it is larger than 16384 x 16384.
std::shared_ptr<const TextureImage> decodeImage(std::span<const std::uint8_t> bytes, const std::string& source);
// Reads and decodes an image file.
std::shared_ptr<const TextureImage> readImageFile(const std::string& path);

// The image as a PNG file's bytes.
std::vector<std::uint8_t> encodePng(const TextureImage& image);

}  // namespace marionette
