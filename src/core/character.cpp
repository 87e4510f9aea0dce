#include "core/character.hpp"

#include "core/error.hpp"

namespace marionette {

void validateCharacter(const Character& c, const std::string& source) {
    if (c.weights.vertexCount() != c.mesh.vertexCount())
        throw InputError(source, 0,
                         "weights have " + std::to_string(c.weights.vertexCount()) + " rows but the mesh has " +
                             std::to_string(c.mesh.vertexCount()) + " vertices");
    for (auto j : c.weights.joints)
        if (static_cast<int>(j) >= c.skeleton.size())
            throw InputError(source, 0,
                             "weights name joint " + std::to_string(j) + " but the skeleton has " +
                                 std::to_string(c.skeleton.size()) + " joints");
}

}  // namespace marionette
