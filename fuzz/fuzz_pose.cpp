// Fuzzes parsePose, then checks what it accepted: one unit quaternion per joint, and the
// Euler angles read back from it give the same rotation (what writePose saves).
#include <cstddef>
#include <cstdint>

#include "core/io/pose_io.hpp"
#include "fuzz_counts.hpp"
#include "fuzz_support.hpp"

using namespace marionette;
using marionette::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text = fuzz::asText(data, size);
    const int jointCount = fuzz::nudged(fuzz::shapeOf(text).rows, fuzz::nudgeOf(size), 1);
    fuzz::acceptOrReject(text, "fuzz.pose", [&] {
        const Pose pose = parsePose(text, "fuzz.pose", jointCount);
        require(pose.size() == jointCount, "one rotation per joint");
        for (int j = 0; j < pose.size(); ++j) {
            const Quat& q = pose.rotations[j];
            require(q.coeffs().allFinite() && std::abs(q.norm() - 1.0f) < 1e-4f, "rotations are unit quaternions");
            const Quat back = quatFromEulerXYZ(pose.euler(j));
            require(std::abs(std::abs(back.dot(q)) - 1.0f) < 1e-3f, "the saved Euler angles give the same rotation");
        }
    });
    return 0;
}
