#include "core/rig/character.hpp"

#include "core/error.hpp"

namespace marionette {

AffineList inverseBindsFromRest(const Skeleton& skeleton) {
    AffineList out(skeleton.size());
    for (int j = 0; j < skeleton.size(); ++j) out[j] = skeleton.restWorld(j).inverse();
    return out;
}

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
    if (static_cast<int>(c.inverseBinds.size()) != c.skeleton.size())
        throw InputError(source, 0,
                         std::to_string(c.inverseBinds.size()) + " inverse bind matrices for " +
                             std::to_string(c.skeleton.size()) + " joints");
    if (!c.mesh.uvTriangles.empty()) {
        if (c.mesh.uvTriangles.size() != c.mesh.triangles.size())
            throw InputError(source, 0,
                             std::to_string(c.mesh.uvTriangles.size()) + " texture coordinate triangles for " +
                                 std::to_string(c.mesh.triangleCount()) + " triangles");
        for (const Triangle& t : c.mesh.uvTriangles)
            for (std::uint32_t i : t)
                if (i >= c.mesh.uvs.size())
                    throw InputError(source, 0,
                                     "texture coordinate " + std::to_string(i) + " out of range (there are " +
                                         std::to_string(c.mesh.uvs.size()) + ")");
    } else if (!c.mesh.uvs.empty() && c.mesh.uvs.size() != c.mesh.positions.size())
        throw InputError(source, 0,
                         std::to_string(c.mesh.uvs.size()) + " texture coordinates for " +
                             std::to_string(c.mesh.vertexCount()) + " vertices");
}

}  // namespace marionette
