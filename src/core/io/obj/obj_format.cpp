#include "core/io/obj/obj_format.hpp"

#include <stdexcept>

#include "core/io/obj/obj_writer.hpp"
#include "core/scene/instance.hpp"

namespace marionette {

AssetWriter objRestMeshWriter() {
    return {
        "obj",
        "Wavefront OBJ: the rest mesh",
        {".obj"},
        [](const Asset& asset, const std::string& path, const AssetWriterOptions& options) {
            const int i = std::max(options.character, 0);
            if (i >= static_cast<int>(asset.characters.size()))
                throw std::invalid_argument(asset.source + ": no character " + std::to_string(i));
            const CharacterPtr& c = asset.characters[std::size_t(i)];
            if (!c->hasMesh()) throw std::invalid_argument(asset.source + ": " + c->name + " has no mesh to write");
            // The rest pose as it looks: the mesh skinned by the rest pose, which is the mesh
            // itself unless the file's inverse binds were made for another pose.
            Instance rest(c);
            writeObj(path, rest.positions(), c->mesh.triangles, "marionette: rest mesh of " + c->name);
        },
    };
}

}  // namespace marionette
