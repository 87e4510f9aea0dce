#include "core/io/asset_cache.hpp"

#include <cstdint>
#include <filesystem>
#include <system_error>

#include "core/io/format_registry.hpp"

namespace marionette {

namespace {

// The file a name reaches: absolute, normal, links resolved where the path exists (a
// course prefix does not exist as such; its folder does).
std::string canonicalPath(const std::string& path) {
    if (path.empty()) return {};
    std::error_code error;
    const std::filesystem::path p = std::filesystem::weakly_canonical(path, error);
    if (!error) return p.string();
    return std::filesystem::absolute(path).lexically_normal().string();
}

}  // namespace

std::string AssetCache::keyOf(const AssetSpec& spec) {
    const AssetFormat* format = findAssetFormat(spec);
    const std::string reader = format ? format->id : "?";
    // A built-in's name is not a path.
    const std::string model = reader == "builtin" ? spec.model : canonicalPath(spec.model);
    std::string key = reader + "|" + model + "|" + canonicalPath(spec.skel) + "|" + canonicalPath(spec.mesh) + "|" +
                      canonicalPath(spec.weights);
    if (spec.rawWeights) key += "|raw";
    if (spec.weightsOptional) key += "|weights-optional";
    // Clips read for one character (a .keys file's lines are relative to its rest pose) are
    // another asset than the same file read for another: one read per character.
    if (spec.clipsFor) key += "|for:" + std::to_string(reinterpret_cast<std::uintptr_t>(spec.clipsFor.get()));
    return key;
}

const Asset& AssetCache::asset(const AssetSpec& spec) {
    const std::string key = keyOf(spec);
    auto it = assets_.find(key);
    if (it == assets_.end()) {
        Asset loaded = loadAsset(spec);  // throws before anything is remembered
        ++loads_;
        it = assets_.emplace(key, std::move(loaded)).first;
    }
    return it->second;
}

}  // namespace marionette
