#include "core/io/keys/keys_format.hpp"

#include <stdexcept>

#include "core/io/keys/keys_file.hpp"
#include "core/io/number_format.hpp"

namespace marionette {

namespace {

Asset readKeysAsset(const AssetSpec& spec) {
    Asset asset;
    asset.source = spec.model;
    asset.format = "keys";
    const Skeleton* skeleton = spec.clipsFor ? &spec.clipsFor->skeleton : nullptr;
    auto clip = std::make_shared<Clip>(readKeys(spec.model, skeleton));
    asset.facts.push_back("clip '" + clip->name + "': " + std::to_string(clip->tracks.size()) + " joints keyed, " +
                          shortest(clip->duration) + " s" +
                          (skeleton ? "" : " (read without a character: rest poses taken as the identity)"));
    asset.clips.push_back(std::move(clip));
    return asset;
}

void writeKeysAsset(const Asset& asset, const std::string& path, const AssetWriterOptions& options) {
    if (asset.clips.empty()) throw std::invalid_argument(asset.source + ": no clip to write as " + path);
    if (options.character < 0 || options.character >= static_cast<int>(asset.characters.size()))
        throw std::invalid_argument(asset.source + ": a .keys file is relative to a character's rest pose, and " +
                                    asset.source + " has no character " + std::to_string(options.character));
    writeKeys(path, *asset.clips.front(), asset.characters[options.character]->skeleton);
}

}  // namespace

AssetFormat keysFormat() {
    return {"keys", "keyframes (.keys: 'key TIME' blocks of pose lines)", {".keys"}, nullptr, readKeysAsset};
}

AssetWriter keysWriter() { return {"keys", "the first clip as keyframes (.keys)", {".keys"}, writeKeysAsset}; }

}  // namespace marionette
