#include "core/io/bvh/bvh_format.hpp"

#include <filesystem>

#include "core/io/bvh/bvh_reader.hpp"
#include "core/io/number_format.hpp"

namespace marionette {

namespace {

Asset readBvhAsset(const AssetSpec& spec) {
    BvhMotion motion = readBvh(spec.model);
    auto c = std::make_shared<Character>();
    c->name = std::filesystem::path(spec.model).stem().string();
    c->sources = {spec.model, spec.model, spec.model};
    c->skeleton = std::move(motion.skeleton);
    c->inverseBinds = inverseBindsFromRest(c->skeleton);
    if (motion.frames == 0) c->warnings.push_back(spec.model + ": no frames (Frames: 0): the skeleton stays at rest");

    Asset asset;
    asset.source = spec.model;
    asset.format = "bvh";
    asset.facts.push_back("motion: " + std::to_string(motion.frames) + " frames, " + shortest(motion.frameTime) +
                          " s a frame (" + shortest(motion.clip.duration) + " s)");
    asset.characters.push_back(std::move(c));
    asset.clips.push_back(std::make_shared<Clip>(std::move(motion.clip)));
    return asset;
}

}  // namespace

AssetFormat bvhFormat() {
    return {"bvh", "BVH motion capture (.bvh: a skeleton and its clip)", {".bvh"}, nullptr, readBvhAsset};
}

}  // namespace marionette
