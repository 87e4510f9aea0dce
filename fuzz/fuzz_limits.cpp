// Fuzzes parseLimits (.limits files: 'JOINT xmin xmax ymin ymax zmin zmax' or 'JOINT cone
// SWING twist TMIN TMAX', degrees, joints by name or index), then checks what it accepted:
// every range ordered and within its bounds, what formatLimits writes reads back as the same
// limits, and a clamped rotation lies inside its joint's range.
#include <cstddef>
#include <cstdint>

#include "core/io/limits/limits_file.hpp"
#include "fuzz_support.hpp"

using namespace marionette;
using marionette::fuzz::require;

namespace {
// Five joints: a chain with a branch, rest rotations on two, and a name that reads as an index.
const Skeleton& skeleton() {
    static const Skeleton s = [] {
        std::vector<Joint> joints(5);
        const char* names[5] = {"hips", "knee", "3", "toe", ""};
        const int parents[5] = {-1, 0, 1, 2, 0};
        for (int j = 0; j < 5; ++j) {
            joints[j].name = names[j];
            joints[j].parent = parents[j];
            if (j > 0) joints[j].rest.translation = Vec3(0.1f * j, -1.0f, 0.2f);
        }
        joints[1].rest.rotation = Quat(Eigen::AngleAxisf(0.7f, Vec3(1, 2, 3).normalized()));
        joints[3].rest.rotation = Quat(Eigen::AngleAxisf(-2.0f, Vec3::UnitY()));
        return Skeleton::fromJoints(std::move(joints));
    }();
    return s;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text = fuzz::asText(data, size);
    const Skeleton& s = skeleton();
    fuzz::acceptOrReject(text, "fuzz.limits", [&] {
        const JointLimits limits = parseLimits(text, "fuzz.limits", s);
        require(limits.size() == s.size(), "one limit per joint");
        for (int j = 0; j < limits.size(); ++j) {
            const JointLimit& l = limits[j];
            if (l.kind == JointLimit::Kind::Euler) {
                for (int a = 0; a < 3; ++a)
                    require(l.minDegrees[a] <= l.maxDegrees[a] && l.minDegrees[a] >= -360 && l.maxDegrees[a] <= 360,
                            "Euler ranges are ordered and within [-360, 360]");
            } else if (l.kind == JointLimit::Kind::SwingTwist) {
                require(l.swingDegrees >= 0 && l.swingDegrees <= 180, "the swing is within [0, 180]");
                require(l.twistMinDegrees <= l.twistMaxDegrees && l.twistMinDegrees >= -180 && l.twistMaxDegrees <= 180,
                        "the twist range is ordered and within [-180, 180]");
            }
            // A turn clamped into the range is inside it.
            const Quat turn = s.joint(j).rest.rotation * Quat(Eigen::AngleAxisf(2.5f, Vec3(0.3f, -1.0f, 0.6f).normalized()));
            require(limits.excessDegrees(j, limits.clamp(j, turn)) < 0.05, "a clamped rotation lies in its range");
        }
        const JointLimits back = parseLimits(formatLimits(limits, s), "fuzz-written.limits", s);
        require(back == limits, "what formatLimits writes reads back as the same limits");
    });
    return 0;
}
