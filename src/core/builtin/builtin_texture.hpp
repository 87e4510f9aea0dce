// The built-in characters' own texture: a stitched, two-tone cloth check that shows how
// UVs run around and along every tube (builtin_texture.cpp draws it).
#pragma once

#include <memory>

#include "core/rig/material.hpp"

namespace marionette {

// 256 x 256, made once and shared.
std::shared_ptr<const TextureImage> builtinClothTexture();

// The built-in's material: the cloth texture, tinted per character.
Material builtinMaterial(const std::string& character);

}  // namespace marionette
