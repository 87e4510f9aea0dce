// The registry of built-in characters.
#include "core/builtin/builtin_characters.hpp"

#include <stdexcept>

#include "core/builtin/builtin_texture.hpp"

namespace marionette {

std::vector<std::string> builtinCharacterNames() { return {"humanoid", "dog", "lamp"}; }

bool isBuiltinCharacter(const std::string& name) {
    for (const auto& n : builtinCharacterNames())
        if (n == name) return true;
    return false;
}

CharacterPtr makeBuiltinCharacter(const std::string& name) {
    Character c;
    if (name == "humanoid") c = makeHumanoid();
    else if (name == "dog") c = makeQuadruped();
    else if (name == "lamp") c = makeDeskLamp();
    else throw std::invalid_argument("no built-in character named '" + name + "'");
    // The tubes' UVs carry the built-ins' own texture: one part, one material.
    if (c.mesh.hasUvs()) {
        c.materials = {builtinMaterial(name)};
        c.mesh.parts = {MeshPart{name, 0, static_cast<std::uint32_t>(c.mesh.triangleCount()), 0}};
    }
    const std::string source = "built-in " + name;
    c.sources = {source, source, source};
    return std::make_shared<Character>(std::move(c));
}

}  // namespace marionette
