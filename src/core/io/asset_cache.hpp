// Loads each model once. Instances that name the same model share one Character, the
// same pointer, so a scene of 100 instances of Model1 holds one skeleton, one mesh and one
// set of weights (and one set of GPU buffers in the renderer); only poses, placements and
// skinned results are per instance. Animation files are read once too.
//
// Two names are the same model when they reach the same file (the path made absolute,
// normalized and with its links resolved: "data/Model1" and "./data/../data/Model1" are
// one) under the same reader and load options.
#pragma once

#include <map>
#include <string>

#include "core/io/asset_spec.hpp"

namespace marionette {

class AssetCache {
public:
    // The asset `spec` names, read on the first request; errors as loadAsset's, and a
    // failed load is not remembered (the next request tries again).
    const Asset& asset(const AssetSpec& spec);
    // Its character that spec.skin picks (pickCharacter).
    CharacterPtr character(const AssetSpec& spec) { return pickCharacter(asset(spec), spec); }

    // How many times a file was read (loadAsset ran): the test that sharing happens.
    int loads() const { return loads_; }
    int size() const { return static_cast<int>(assets_.size()); }
    void clear() { assets_.clear(); }

    // The key two specs share exactly when they name the same model.
    static std::string keyOf(const AssetSpec& spec);

private:
    std::map<std::string, Asset> assets_;
    int loads_ = 0;
};

}  // namespace marionette
