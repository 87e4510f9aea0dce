// Fuzzes parseSceneFile (scene files: JSON, every value checked with its JSON pointer),
// then checks what it accepted: every number finite, no zero scale, colors in 0..1, a
// light with a direction, known skinning methods; and what formatSceneFile writes reads
// back as the same scene, written again as the same text.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/io/scene/scene_file.hpp"
#include "core/skinning/skinning_method.hpp"
#include "fuzz_support.hpp"

using namespace marionette;
using marionette::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text = fuzz::asText(data, size);
    fuzz::acceptOrReject(text, "fuzz.scene", [&] {
        const SceneFile scene = parseSceneFile(text, "fuzz.scene");
        const SceneSettings& s = scene.settings;
        require(s.lightDirection.allFinite() && s.lightDirection.norm() > 0, "the light has a direction");
        require(!s.camera.distance || *s.camera.distance > 0, "camera distances are positive");
        require(!s.camera.pitchDegrees || std::abs(*s.camera.pitchDegrees) <= 90, "pitches are -90..90");
        for (const SceneFileInstance& i : scene.instances) {
            require(!i.model.empty(), "every instance has a model");
            require(i.placement.position.allFinite() && i.placement.rotationDegrees.allFinite(), "placements are finite");
            require(i.placement.scale.allFinite() && (i.placement.scale.array() != 0).all(), "scales are finite, not zero");
            require(!i.color || ((i.color->array() >= 0).all() && (i.color->array() <= 1).all()), "colors are 0..1");
            require(i.method.empty() || findSkinningMethod(i.method), "methods are in the table");
            require(i.pose.empty() || i.anim.empty(), "a pose or a clip, not both");
            require(std::isfinite(i.timeOffset), "time offsets are finite");
        }
        const std::string written = formatSceneFile(scene);
        const SceneFile back = parseSceneFile(written, "fuzz-written.scene");
        require(back == scene, "what formatSceneFile writes reads back as the same scene");
        require(formatSceneFile(back) == written, "written again, the same text");
    });
    return 0;
}
