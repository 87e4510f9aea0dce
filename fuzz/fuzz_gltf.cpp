// Fuzzes the glTF path the way opening a .gltf or .glb does: tinygltf's parse (JSON and
// the GLB container, data: URIs), then Marionette's accessor, hierarchy, skin, mesh,
// material and animation handling (io/gltf/). External files are never read.
//
// Accepted input must make consistent characters (validateCharacter holds, one skinned
// position per vertex, clips on joints that exist), and what the writer makes of it must
// read back: a file Marionette writes is one it reads. Rejected input must be an
// InputError that names the file and says something.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <span>

#include "core/io/gltf/gltf_reader.hpp"
#include "core/io/gltf/gltf_writer.hpp"
#include "core/scene/instance.hpp"
#include "fuzz_support.hpp"

using namespace marionette;
using marionette::fuzz::require;

namespace {

void checkAsset(const Asset& asset, const AssetSpec& spec) {
    for (const CharacterPtr& c : asset.characters) {
        validateCharacter(*c, "fuzz.glb");  // throws (a finding) if the reader let a broken character through
        require(c->inverseBinds.size() == std::size_t(c->skeleton.size()), "one inverse bind per joint");
        if (!c->hasMesh()) continue;
        Instance rest(c);
        require(rest.positions().size() == c->mesh.positions.size(), "one skinned position per vertex");
    }
    const int target = spec.skin < 0 ? 0 : spec.skin;
    for (const ClipPtr& clip : asset.clips) {
        require(target < int(asset.characters.size()), "clips without a character");
        for (const JointTrack& t : clip->tracks)
            require(t.joint >= 0 && t.joint < asset.characters[std::size_t(target)]->skeleton.size(), "a track on a joint that does not exist");
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::span<const std::uint8_t> bytes(data, size);
    AssetSpec spec;
    Asset asset;
    try {
        asset = parseGltf(bytes, "fuzz.glb", spec);
    } catch (const InputError& e) {
        require(e.file() == "fuzz.glb", "the error names another file");
        require(std::strlen(e.what()) > std::strlen("fuzz.glb: "), "the error says nothing");
        return 0;
    }
    checkAsset(asset, spec);

    // What Marionette writes, it reads.
    std::vector<std::uint8_t> written;
    try {
        written = encodeGltf(asset, {});
    } catch (const std::exception&) {
        return 0;  // the writer refuses what glTF cannot hold (a key before time 0, ...)
    }
    try {
        const Asset back = parseGltf(written, "fuzz-written.glb", spec);
        require(back.characters.size() == asset.characters.size(), "the written file has other characters");
        checkAsset(back, spec);
    } catch (const InputError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        require(false, "Marionette cannot read the file it wrote");
    }
    return 0;
}
