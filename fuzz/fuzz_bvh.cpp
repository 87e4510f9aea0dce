// Fuzzes parseBvh (BVH hierarchy and motion), then checks what it accepted: one tree, a clip
// that fits it with one key a frame per animated channel at k * Frame Time, and poses that
// are finite with unit rotations wherever the clip is sampled.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/anim/clip_check.hpp"
#include "core/anim/sampling_job.hpp"
#include "core/io/bvh/bvh_reader.hpp"
#include "fuzz_support.hpp"

using namespace marionette;
using marionette::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text = fuzz::asText(data, size);
    fuzz::acceptOrReject(text, "fuzz.bvh", [&] {
        const BvhMotion m = parseBvh(text, "fuzz.bvh");
        require(!m.skeleton.empty() && m.skeleton.joint(m.skeleton.root()).parent == -1, "one rooted tree");
        require(clipProblem(m.clip, m.skeleton.size()).empty(), "the clip fits the skeleton");
        require(m.frameTime > 0 && std::isfinite(m.frameTime), "a positive frame time");
        for (const JointTrack& t : m.clip.tracks)
            for (const auto* times : {&t.rotation.times, &t.translation.times}) {
                require(times->empty() || static_cast<int>(times->size()) == m.frames, "one key a frame");
                for (std::size_t k = 0; k < times->size(); ++k)
                    require((*times)[k] == static_cast<float>(k * double(m.frameTime)), "frame k at k * Frame Time");
            }
        ClipSampler sampler(std::make_shared<Clip>(m.clip), m.skeleton);
        Pose pose;
        for (float t : {-1.0f, 0.0f, 0.5f * m.clip.duration, m.clip.duration, m.clip.duration + 1}) {
            sampler.sample(t, pose);
            for (const Transform& x : pose.local) {
                require(std::abs(x.rotation.norm() - 1.0f) < 1e-4f, "unit rotations");
                require(x.translation.allFinite(), "finite translations");
            }
        }
    });
    return 0;
}
