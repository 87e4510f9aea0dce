#include "core/io/limits/limits_file.hpp"

#include <vector>

#include "core/io/atomic_file.hpp"
#include "core/io/number_format.hpp"
#include "core/io/text_scanner.hpp"

namespace marionette {

namespace {

constexpr const char* kForms = "'JOINT xmin xmax ymin ymax zmin zmax' or 'JOINT cone SWING twist TMIN TMAX' (degrees)";

int jointOf(const TextScanner& in, std::string_view field, const Skeleton& skeleton) {
    const int byName = skeleton.find(std::string(field));
    if (byName >= 0) return byName;
    bool digits = !field.empty();
    for (char c : field) digits = digits && c >= '0' && c <= '9';
    if (digits && field.size() < 10) {
        const std::int64_t index = in.parseInt(field, "joint index");
        if (index < skeleton.size()) return static_cast<int>(index);
    }
    in.fail("no joint " + quoted(field) + " in the skeleton (a name, or an index 0.." +
            std::to_string(skeleton.size() - 1) + ")");
}

float angle(const TextScanner& in, std::string_view field, const char* what, float lo, float hi) {
    const float a = in.parseFloat(field, what);
    if (a < lo || a > hi)
        in.fail(std::string(what) + " " + quoted(field) + " is outside [" + shortest(lo) + ", " + shortest(hi) + "] degrees");
    return a;
}

void checkRange(const TextScanner& in, float lo, float hi, const char* what) {
    if (lo > hi) in.fail(std::string(what) + ": the minimum " + shortest(lo) + " is above the maximum " + shortest(hi));
}

// True when `name` written as a JOINT field reads back as joint j.
bool nameReadsBack(const std::string& name, int j, const Skeleton& skeleton) {
    if (name.empty() || skeleton.find(name) != j) return false;
    for (char c : name)
        if (isFieldSeparator(c) || c == '#' || c == '\n') return false;
    return true;
}

}  // namespace

JointLimits parseLimits(std::string_view text, const std::string& source, const Skeleton& skeleton) {
    TextScanner in(text, source);
    JointLimits limits(skeleton);
    std::vector<int> lineOf(skeleton.size(), 0);
    while (in.nextLine()) {
        const auto& f = in.fields();
        if (f.empty()) continue;
        const int joint = jointOf(in, f[0], skeleton);
        if (lineOf[joint] > 0)
            in.fail("joint " + quoted(f[0]) + " is limited twice (first on line " + std::to_string(lineOf[joint]) + ")");
        lineOf[joint] = in.lineNumber();
        if (f.size() >= 2 && f[1] == "cone") {
            if (f.size() != 6 || f[3] != "twist")
                in.fail("expected 'JOINT cone SWING twist TMIN TMAX' (degrees), got " + std::to_string(f.size()) + " fields");
            const float swing = angle(in, f[2], "swing", 0.0f, 180.0f);
            const float tmin = angle(in, f[4], "twist minimum", -180.0f, 180.0f);
            const float tmax = angle(in, f[5], "twist maximum", -180.0f, 180.0f);
            checkRange(in, tmin, tmax, "twist");
            limits.set(joint, JointLimit::swingTwist(swing, tmin, tmax));
            continue;
        }
        if (f.size() != 7) in.fail("expected " + std::string(kForms) + ", got " + std::to_string(f.size()) + " fields");
        static const char* const kNames[6] = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
        float v[6];
        for (int k = 0; k < 6; ++k) v[k] = angle(in, f[k + 1], kNames[k], -360.0f, 360.0f);
        checkRange(in, v[0], v[1], "x");
        checkRange(in, v[2], v[3], "y");
        checkRange(in, v[4], v[5], "z");
        limits.set(joint, JointLimit::euler(Vec3(v[0], v[2], v[4]), Vec3(v[1], v[3], v[5])));
    }
    return limits;
}

JointLimits readLimits(const std::string& path, const Skeleton& skeleton) {
    return parseLimits(readTextFile(path), path, skeleton);
}

std::string formatLimits(const JointLimits& limits, const Skeleton& skeleton) {
    std::string out =
        "# marionette joint limits, degrees: JOINT xmin xmax ymin ymax zmin zmax (Euler, R = Rz*Ry*Rx on the rest"
        " rotation) or JOINT cone SWING twist TMIN TMAX\n";
    for (int j = 0; j < limits.size(); ++j) {
        const JointLimit& l = limits[j];
        if (!l.limited()) continue;
        const std::string& name = skeleton.joint(j).name;
        out += nameReadsBack(name, j, skeleton) ? name : std::to_string(j);
        auto number = [&](float v) {
            out += ' ';
            appendShortest(out, v);
        };
        if (l.kind == JointLimit::Kind::Euler) {
            for (int axis = 0; axis < 3; ++axis) {
                number(l.minDegrees[axis]);
                number(l.maxDegrees[axis]);
            }
        } else {
            out += " cone";
            number(l.swingDegrees);
            out += " twist";
            number(l.twistMinDegrees);
            number(l.twistMaxDegrees);
        }
        out += '\n';
    }
    return out;
}

void writeLimits(const std::string& path, const JointLimits& limits, const Skeleton& skeleton) {
    writeFileAtomically(path, formatLimits(limits, skeleton));
}

}  // namespace marionette
