#include "core/io/gltf/gltf_format.hpp"

#include "core/io/gltf/gltf_reader.hpp"
#include "core/io/gltf/gltf_writer.hpp"

namespace marionette {

AssetFormat gltfFormat() {
    return {
        "gltf",
        "glTF 2.0: .gltf or .glb (every skin a character; --skin N picks one)",
        {".gltf", ".glb"},
        nullptr,
        readGltf,
    };
}

AssetWriter gltfWriter() {
    return {
        "gltf",
        "glTF 2.0: .glb (binary) or .gltf (JSON, buffers embedded): skeleton, meshes, weights, inverse binds, materials, "
        "textures, animations",
        {".glb", ".gltf"},
        [](const Asset& asset, const std::string& path, const AssetWriterOptions& options) {
            GltfWriteOptions o;
            o.binary = lowerExtension(path) == ".glb";
            o.character = options.character;
            o.notes = options.notes;
            writeGltf(asset, path, o);
        },
    };
}

}  // namespace marionette
