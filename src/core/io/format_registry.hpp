// The formats Marionette reads and writes, as tables. A new format is one reader (a file
// or folder of its own under io/) and one line in format_registry.cpp.
//
// A MODEL argument is matched, in order: explicit course files (--skel/--mesh/--weights)
// go to the course reader; a name with a registered extension goes to that extension's
// reader; anything else is offered to each reader's claims() in table order (the built-in
// names, then course prefixes, P for P.skel).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/io/asset_spec.hpp"

namespace marionette {

struct AssetFormat {
    const char* id;           // "course", "builtin", "gltf", ...
    const char* description;  // for --help and the error that lists what can be opened
    std::vector<std::string> extensions;  // lower case, with the dot: {".glb", ".gltf"}
    // Takes a MODEL without a registered extension (a prefix, a name)? nullptr: never.
    bool (*claims)(const AssetSpec& spec);
    Asset (*read)(const AssetSpec& spec);
};

// How an asset is written: by the output's extension (convert, pose -o, weights -o).
struct AssetWriterOptions {
    int character = 0;  // which of the asset's characters; -1: all (glTF), in formats that hold several
    std::vector<std::string>* notes = nullptr;  // where a writer says what it had to change (convert prints them)
};
struct AssetWriter {
    const char* id;
    const char* description;
    std::vector<std::string> extensions;
    void (*write)(const Asset& asset, const std::string& path, const AssetWriterOptions& options);
};

std::span<const AssetFormat> assetFormats();
std::span<const AssetWriter> assetWriters();

// The reader for `spec`, or nullptr when none takes it.
const AssetFormat* findAssetFormat(const AssetSpec& spec);
// The writer for a path's extension, or nullptr.
const AssetWriter* findAssetWriter(const std::string& path);

// ".GLB" -> ".glb"; "" when the name has none.
std::string lowerExtension(const std::string& path);

}  // namespace marionette
