#include "core/io/pose_file.hpp"

#include "core/io/atomic_file.hpp"
#include "core/io/number_format.hpp"
#include "core/io/text_scanner.hpp"

namespace marionette {

namespace {

constexpr const char* kLineForm = "'rx ry rz [t X Y Z] [s X Y Z]'";

Vec3 parseVec3(const TextScanner& in, const std::vector<std::string_view>& f, std::size_t at, const char* what) {
    const std::string w(what);
    return {in.parseFloat(f[at], (w + " x").c_str()), in.parseFloat(f[at + 1], (w + " y").c_str()),
            in.parseFloat(f[at + 2], (w + " z").c_str())};
}

void appendVec3(std::string& out, const Vec3& v) {
    for (int i = 0; i < 3; ++i) {
        if (i > 0) out += ' ';
        appendShortest(out, v[i]);
    }
}

}  // namespace

Transform parsePoseLine(const TextScanner& in, const std::vector<std::string_view>& f, const Joint& joint,
                        PoseLineParts* given) {
    if (f.size() < 3) in.fail("expected " + std::string(kLineForm) + ", got " + std::to_string(f.size()) + " fields");
    const Vec3 euler(in.parseFloat(f[0], "rx"), in.parseFloat(f[1], "ry"), in.parseFloat(f[2], "rz"));
    Transform local = joint.rest;
    local.rotation = (joint.rest.rotation * quatFromEulerXYZ(euler)).normalized();
    bool haveT = false, haveS = false;
    for (std::size_t k = 3; k < f.size(); k += 4) {
        const bool t = f[k] == "t", s = f[k] == "s";
        if (!t && !s) in.fail("expected 't' or 's' after the angles, got " + quoted(f[k]) + " (a line is " + kLineForm + ")");
        if ((t && haveT) || (s && haveS)) in.fail(std::string("'") + (t ? "t" : "s") + "' given twice");
        if (k + 4 > f.size())
            in.fail(std::string("'") + (t ? "t" : "s") + "' needs three numbers X Y Z");
        if (t) local.translation = parseVec3(in, f, k + 1, "t");
        else local.scale = parseVec3(in, f, k + 1, "s");
        (t ? haveT : haveS) = true;
    }
    if (given) *given = {euler, haveT, haveS};
    return local;
}

Pose parsePose(std::string_view text, const std::string& source, const Skeleton& skeleton) {
    TextScanner in(text, source);
    Pose pose = Pose::rest(skeleton);
    const int jointCount = skeleton.size();
    int joint = 0;
    while (in.nextLine()) {
        const auto& f = in.fields();
        if (f.empty()) continue;
        if (f.size() < 3) in.fail("expected " + std::string(kLineForm) + ", got " + std::to_string(f.size()) + " fields");
        if (joint == jointCount)
            in.fail("more pose lines than the skeleton's " + std::to_string(jointCount) + " joints");
        pose[joint] = parsePoseLine(in, f, skeleton.joint(joint));
        ++joint;
    }
    return pose;
}

Pose readPose(const std::string& path, const Skeleton& skeleton) {
    return parsePose(readTextFile(path), path, skeleton);
}

void appendPoseLine(std::string& out, const Transform& local, const Joint& joint, const Vec3& hint, Vec3* angles) {
    constexpr float kSame = 0.0f;  // t and s are written whenever they differ from the rest at all
    const Vec3 euler = eulerXYZNear(joint.rest.rotation.conjugate() * local.rotation, hint);
    if (angles) *angles = euler;
    appendVec3(out, euler);
    if ((local.translation - joint.rest.translation).cwiseAbs().maxCoeff() > kSame) {
        out += " t ";
        appendVec3(out, local.translation);
    }
    if ((local.scale - joint.rest.scale).cwiseAbs().maxCoeff() > kSame) {
        out += " s ";
        appendVec3(out, local.scale);
    }
}

std::string formatPose(const Pose& pose, const Skeleton& skeleton) {
    std::string out = "# marionette pose v2: one line a joint, rx ry rz in radians (R = Rz*Ry*Rx on the rest rotation)"
                      " [t X Y Z: local translation] [s X Y Z: local scale]\n";
    for (int j = 0; j < pose.size(); ++j) {
        const Joint& joint = skeleton.joint(j);
        appendPoseLine(out, pose[j], joint);
        out += "  # " + std::to_string(j) + " " + joint.name + "\n";
    }
    return out;
}

void writePose(const std::string& path, const Pose& pose, const Skeleton& skeleton) {
    writeFileAtomically(path, formatPose(pose, skeleton));
}

}  // namespace marionette
