// glTF 2.0 in the format registry: the reader (.gltf, .glb) and the writer.
#pragma once

#include "core/io/format_registry.hpp"

namespace marionette {

AssetFormat gltfFormat();
// Writes .glb or .gltf by the path's extension; AssetWriterOptions::character -1 writes
// every character of the asset.
AssetWriter gltfWriter();

}  // namespace marionette
