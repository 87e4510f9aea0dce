#include "core/io/pose_io.hpp"

#include "core/io/atomic_file.hpp"
#include "core/io/text_scanner.hpp"

namespace marionette {

Pose parsePose(std::string_view text, const std::string& source, int jointCount) {
    TextScanner in(text, source);
    Pose pose = Pose::identity(jointCount);
    int joint = 0;
    while (in.nextLine()) {
        const auto& f = in.fields();
        if (f.empty()) continue;
        if (f.size() != 3) in.fail("expected 'rx ry rz', got " + std::to_string(f.size()) + " fields");
        if (joint == jointCount)
            in.fail("more pose lines than the skeleton's " + std::to_string(jointCount) + " joints");
        pose.setEuler(joint++, Vec3(in.parseFloat(f[0], "rx"), in.parseFloat(f[1], "ry"), in.parseFloat(f[2], "rz")));
    }
    return pose;
}

Pose readPose(const std::string& path, int jointCount) { return parsePose(readTextFile(path), path, jointCount); }

void writePose(const std::string& path, const Pose& pose, const Skeleton& skeleton) {
    writeFileAtomically(path, [&](std::FILE* out) {
        std::fputs("# marionette pose: one line a joint, rx ry rz in radians, R = Rz*Ry*Rx\n", out);
        for (int j = 0; j < pose.size(); ++j) {
            const Vec3 e = pose.euler(j);
            std::fprintf(out, "%.9g %.9g %.9g  # %d %s\n", e.x(), e.y(), e.z(), j, skeleton.joint(j).name.c_str());
        }
    });
}

}  // namespace marionette
