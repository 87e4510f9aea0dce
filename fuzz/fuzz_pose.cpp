// Fuzzes parsePose (pose files v2: angles, then optional `t X Y Z` and `s X Y Z`), then
// checks what it accepted: one unit quaternion and finite channels per joint, and what
// writePose would save reads back as the same pose.
#include <cstddef>
#include <cstdint>

#include "core/io/pose_file.hpp"
#include "fuzz_counts.hpp"
#include "fuzz_chain.hpp"
#include "fuzz_support.hpp"

using namespace marionette;
using marionette::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text = fuzz::asText(data, size);
    const int jointCount = fuzz::nudged(fuzz::shapeOf(text).rows, fuzz::nudgeOf(size), 1);
    const Skeleton skeleton = fuzz::restChain(jointCount);
    fuzz::acceptOrReject(text, "fuzz.pose", [&] {
        const Pose pose = parsePose(text, "fuzz.pose", skeleton);
        require(pose.size() == jointCount, "one transform per joint");
        for (int j = 0; j < pose.size(); ++j) {
            const Quat& q = pose[j].rotation;
            require(q.coeffs().allFinite() && std::abs(q.norm() - 1.0f) < 1e-4f, "rotations are unit quaternions");
            require(pose[j].translation.allFinite() && pose[j].scale.allFinite(), "translations and scales are finite");
        }
        // What writePose saves reads back as this pose (angles within float rounding).
        const Pose back = parsePose(formatPose(pose, skeleton), "fuzz-written.pose", skeleton);
        for (int j = 0; j < pose.size(); ++j) {
            require(std::abs(std::abs(back[j].rotation.dot(pose[j].rotation)) - 1.0f) < 1e-3f,
                    "the saved Euler angles give the same rotation");
            require(back[j].translation == pose[j].translation && back[j].scale == pose[j].scale,
                    "translations and scales are saved exactly");
        }
    });
    return 0;
}
