// A glTF 2.0 file parsed by tinygltf, before anything of Marionette's is made from it:
// `.gltf` (JSON, with external or data-URI buffers) or `.glb` (binary container). Images
// are kept encoded (Image::image holds the file's bytes, as_is = true) and decoded later
// only where a material uses them.
//
// Errors name the file and, where the problem has a place, a JSON pointer:
//     model.glb: /accessors/3: count 900 exceeds its buffer view (800 elements)
// (gltfError below). Internal to io/gltf/.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <tiny_gltf.h>

namespace marionette::gltf {

struct Document {
    tinygltf::Model model;
    std::string source;  // the path as the user gave it, for messages
    bool binary = false;
};

// Reads a .gltf or .glb (told apart by the content, not the extension). External buffers
// and images are read relative to the file's folder.
Document readDocument(const std::string& path);

// Parses bytes already in memory. With allowExternalFiles false, a URI that names a file
// is an error (data: URIs and the GLB buffer still work): what the fuzz target uses.
Document parseDocument(std::span<const std::uint8_t> bytes, const std::string& source, const std::string& baseDir,
                       bool allowExternalFiles);

// "/accessors/3"
std::string pointer(const char* collection, int index);

// Throws InputError(source, 0, "<where>: <what>").
[[noreturn]] void fail(const std::string& source, const std::string& where, const std::string& what);

}  // namespace marionette::gltf
