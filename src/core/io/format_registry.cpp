// The tables of readers and writers. One line a format.
#include "core/io/format_registry.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/io/assimp/assimp_format.hpp"
#include "core/io/builtin_format.hpp"
#include "core/io/bvh/bvh_format.hpp"
#include "core/io/course/course_format.hpp"
#include "core/io/keys/keys_format.hpp"
#include "core/io/gltf/gltf_format.hpp"
#include "core/io/obj/obj_format.hpp"

namespace marionette {

namespace {

const AssetFormat kFormats[] = {
    builtinFormat(),
    courseFormat(),
    keysFormat(),
    bvhFormat(),
    gltfFormat(),
    assimpFormat(),
};

const AssetWriter kWriters[] = {
    objRestMeshWriter(),
    keysWriter(),
    gltfWriter(),
    courseWriter(),
};

}  // namespace

std::span<const AssetFormat> assetFormats() { return kFormats; }
std::span<const AssetWriter> assetWriters() { return kWriters; }

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

const AssetFormat* findAssetFormat(const AssetSpec& spec) {
    if (spec.hasExplicitCourseFiles()) {
        for (const AssetFormat& f : kFormats)
            if (std::string_view(f.id) == "course") return &f;
    }
    const std::string ext = lowerExtension(spec.model);
    if (!ext.empty())
        for (const AssetFormat& f : kFormats)
            if (std::find(f.extensions.begin(), f.extensions.end(), ext) != f.extensions.end()) return &f;
    for (const AssetFormat& f : kFormats)
        if (f.claims && f.claims(spec)) return &f;
    return nullptr;
}

const AssetWriter* findAssetWriter(const std::string& path) {
    const std::string ext = lowerExtension(path);
    for (const AssetWriter& w : kWriters)
        if (std::find(w.extensions.begin(), w.extensions.end(), ext) != w.extensions.end()) return &w;
    return nullptr;
}

}  // namespace marionette
