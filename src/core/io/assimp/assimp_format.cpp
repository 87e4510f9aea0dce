#include "core/io/assimp/assimp_format.hpp"

#include "core/io/assimp/assimp_reader.hpp"

namespace marionette {

AssetFormat assimpFormat() {
    return {
        "assimp",
        "FBX, Collada (.dae) and the other formats Assimp reads (.3ds, .blend, .x, .ms3d, ...)",
        assimpExtensions(),
        nullptr,
        readAssimp,
    };
}

}  // namespace marionette
