// Fuzzes parseKeys (.keys files: `key TIME [step|linear|spline]` blocks of pose lines), for a
// skeleton and without one, then checks what it accepted: a clip the sampler takes, unit
// rotations, finite channels, and a file formatKeys writes that reads back with the same
// values at every key.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/anim/clip_check.hpp"
#include "core/anim/clip_evaluation.hpp"
#include "core/anim/sampling_job.hpp"
#include "core/io/keys/keys_file.hpp"
#include "fuzz_counts.hpp"
#include "fuzz_chain.hpp"
#include "fuzz_support.hpp"

using namespace marionette;
using marionette::fuzz::require;

namespace {
// The chain's root is scaled too: key lines apply on top of a rest scale.
const Vec3 kRootScale(1, 2, 1);


// The most joint lines any key has: the joint count that fits.
int linesPerKey(std::string_view text) {
    TextScanner in(text, "");
    int most = 0, lines = 0;
    while (in.nextLine()) {
        const auto& f = in.fields();
        if (f.empty()) continue;
        if (f[0] == "key") lines = 0;
        else most = std::max(most, ++lines);
    }
    return most;
}

void checkClip(const Clip& clip, const Skeleton& skeleton) {
    require(clipProblem(clip, skeleton.size()).empty(), "the clip fits its skeleton");
    require(std::isfinite(clip.duration) && clip.duration >= 0, "a finite duration");
    for (const JointTrack& t : clip.tracks)
        for (const Quat& q : t.rotation.values) require(std::abs(q.norm() - 1.0f) < 1e-4f, "rotations are unit quaternions");
    // The sampler and the direct evaluation agree at the keys.
    ClipSampler sampler(std::make_shared<Clip>(clip), skeleton);
    Pose a, b;
    for (const JointTrack& t : clip.tracks)
        for (float time : t.rotation.times) {
            sampler.sample(time, a);
            evaluateClip(clip, skeleton, time, b);
            require(a.nearlyEquals(b, 0.0f), "the sampler agrees with the direct evaluation");
        }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text = fuzz::asText(data, size);
    fuzz::acceptOrReject(text, "fuzz.keys", [&] { checkClip(parseKeys(text, "fuzz.keys", nullptr), fuzz::restChain(std::max(1, linesPerKey(text)), kRootScale)); });
    const int jointCount = fuzz::nudged(std::max(1, linesPerKey(text)), fuzz::nudgeOf(size), 1);
    const Skeleton skeleton = fuzz::restChain(jointCount, kRootScale);
    fuzz::acceptOrReject(text, "fuzz.keys", [&] {
        const Clip clip = parseKeys(text, "fuzz.keys", &skeleton);
        checkClip(clip, skeleton);
        // What writeKeys would save reads back with the same values at every key time.
        const Clip back = parseKeys(formatKeys(clip, skeleton), "fuzz-written.keys", &skeleton);
        Pose a, b;
        for (const JointTrack& t : clip.tracks)
            for (const auto* times : {&t.rotation.times, &t.translation.times, &t.scale.times})
                for (float time : *times) {
                    evaluateClip(clip, skeleton, time, a);
                    evaluateClip(back, skeleton, time, b);
                    for (int j = 0; j < a.size(); ++j) {
                        require(std::abs(std::abs(a[j].rotation.dot(b[j].rotation)) - 1.0f) < 1e-3f, "saved rotations read back");
                        require(a[j].translation == b[j].translation && a[j].scale == b[j].scale,
                                "saved translations and scales read back exactly");
                    }
                }
    });
    return 0;
}
