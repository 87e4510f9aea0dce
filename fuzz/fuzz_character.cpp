// Fuzzes a whole character the way loading one does (the course format reader, io/course/course_format.cpp), then poses and
// skins it with every skinning method. The input holds the files one after another,
// separated by lines that are exactly "%%":   .skel %% .obj %% .attach [%% pose]
// Whatever the readers accept together must skin to finite positions for a finite pose
// of a finite skeleton; every joint index and vertex index the kernels touch must exist.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "core/rig/character.hpp"
#include "core/io/course/attach_reader.hpp"
#include "core/io/obj/obj_reader.hpp"
#include "core/io/pose_file.hpp"
#include "core/io/course/skel_reader.hpp"
#include "core/scene/instance.hpp"
#include "fuzz_support.hpp"

using namespace marionette;
using marionette::fuzz::require;

namespace {

// The input's sections; a missing one is empty.
std::vector<std::string_view> sections(std::string_view text) {
    std::vector<std::string_view> parts;
    std::size_t start = 0;
    for (std::size_t pos = 0; parts.size() < 3;) {
        const std::size_t found = text.find("\n%%\n", pos);
        if (found == std::string_view::npos) break;
        parts.push_back(text.substr(start, found + 1 - start));
        start = pos = found + 4;
    }
    parts.push_back(text.substr(start));
    parts.resize(4);
    return parts;
}

bool finiteBind(const Character& c) {
    for (int j = 0; j < c.skeleton.size(); ++j)
        if (!c.skeleton.restWorld(j).matrix().allFinite() || !c.inverseBinds[j].matrix().allFinite()) return false;
    return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto part = sections(fuzz::asText(data, size));
    auto c = std::make_shared<Character>();
    try {
        c->skeleton = parseSkel(part[0], "fuzz.skel");
        c->mesh = parseObj(part[1], "fuzz.obj");
        c->weights = parseAttach(part[2], "fuzz.attach", c->skeleton.size(), c->mesh.vertexCount());
        c->inverseBinds = inverseBindsFromRest(c->skeleton);
        normalizeRows(c->weights, static_cast<std::uint32_t>(c->skeleton.root()));
        validateCharacter(*c, "fuzz.attach");
    } catch (const InputError&) {
        return 0;  // each reader's errors are checked by its own target
    }
    Pose pose = Pose::rest(c->skeleton);
    if (!part[3].empty()) {
        try {
            pose = parsePose(part[3], "fuzz.pose", c->skeleton);
        } catch (const InputError&) {
        }
    }
    bool finiteWeights = true;
    // Negative weights (warned about at load) may cancel to nothing; that is no kernel bug.
    for (float w : c->weights.weights) finiteWeights = finiteWeights && std::isfinite(w) && w >= 0.0f && w <= 1e6f;
    for (const SkinningMethod* method : skinningMethods()) {
        Instance posed(c);
        posed.method = method;
        posed.setPose(pose);
        const auto& positions = posed.positions();
        require(positions.size() == c->mesh.positions.size(), "one skinned position per vertex");
        posed.faceNormals();
        // Coordinates of ordinary size, weights of ordinary size: the result must be finite.
        bool ordinary = finiteWeights && finiteBind(*c);
        for (const Vec3& p : c->mesh.positions) ordinary = ordinary && p.cwiseAbs().maxCoeff() <= 1e6f;
        for (const Joint& j : c->skeleton.joints()) ordinary = ordinary && j.rest.translation.cwiseAbs().maxCoeff() <= 1e6f;
        // A pose's own translations and scales count too (v2 files carry them).
        for (const Transform& t : pose.local)
            ordinary = ordinary && t.translation.cwiseAbs().maxCoeff() <= 1e6f && t.scale.cwiseAbs().maxCoeff() <= 1e6f;
        if (ordinary)
            for (const Vec3& p : positions) require(p.allFinite(), "ordinary input skins to finite positions");
    }
    return 0;
}
