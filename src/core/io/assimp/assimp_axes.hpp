// Units and axes of a file Assimp read, and the transform that brings them to glTF's
// convention (Y up, the front facing +Z, meters). Internal to io/assimp/.
#pragma once

#include <string>

#include "core/math.hpp"

struct aiScene;

namespace marionette::assimp {

struct SourceAxes {
    Affine toGltf = Affine::Identity();  // what to apply at the root
    std::string units;                   // for `info`: "centimeters (FBX UnitScaleFactor 1), converted to meters"
    std::string upAxis;                  // "+Z in the file, converted to +Y"
};

// From the FBX importer's scene metadata (UpAxis, FrontAxis, CoordAxis and their signs,
// UnitScaleFactor in centimeters); Collada is converted by Assimp itself, and `format`
// ("fbx", "dae", ...) says which case this is. Other formats are taken as they are.
SourceAxes sourceAxes(const aiScene& scene, const std::string& format);

}  // namespace marionette::assimp
