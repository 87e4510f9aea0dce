#include "core/io/keys/keys_file.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "core/anim/clip_check.hpp"
#include "core/anim/clip_evaluation.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/number_format.hpp"
#include "core/io/pose_file.hpp"
#include "core/io/text_scanner.hpp"

namespace marionette {

namespace {

constexpr const char* kKeyForm = "'key TIME [step|linear|spline]'";

struct JointKey {
    float time;
    Interpolation interpolation;
    Transform value;
    PoseLineParts given;
};

Interpolation parseInterpolation(const TextScanner& in, std::string_view word) {
    if (word == "step") return Interpolation::Step;
    if (word == "linear") return Interpolation::Linear;
    if (word == "spline") return Interpolation::Spline;
    in.fail(quoted(word) + " is not an interpolation: step, linear or spline");
}

template <class T>
void addKey(Keyframes<T>& k, const JointKey& key, const T& value) {
    k.times.push_back(key.time);
    k.values.push_back(value);
    k.interpolation.push_back(key.interpolation);
}

// A joint's keys as channels. With a skeleton, t and s have a key wherever the joint has one
// (the rest value where the line left them out), and a channel that never leaves the rest is
// dropped: no channel means the rest.
JointTrack trackOf(int joint, const std::vector<JointKey>& keys, const Joint& rest, bool bound) {
    JointTrack track;
    track.joint = joint;
    bool turns = false, moves = false, scales = false;
    for (const JointKey& k : keys) {
        addKey(track.rotation, k, k.value.rotation);
        turns = turns || k.given.euler != Vec3::Zero();
        if (bound || k.given.translation) addKey(track.translation, k, k.value.translation);
        if (bound || k.given.scale) addKey(track.scale, k, k.value.scale);
        // Unbound, a written `t` is a key even at the origin (the real rest is unknown).
        moves = moves || (bound ? k.value.translation != rest.rest.translation : k.given.translation);
        scales = scales || (bound ? k.value.scale != rest.rest.scale : k.given.scale);
    }
    if (!turns) track.rotation = {};
    if (!moves) track.translation = {};
    if (!scales) track.scale = {};
    return track;
}

}  // namespace

Clip parseKeys(std::string_view text, const std::string& source, const Skeleton* skeleton) {
    TextScanner in(text, source);
    std::vector<std::vector<JointKey>> perJoint;
    bool haveKey = false;
    float time = 0;
    Interpolation interpolation = Interpolation::Spline;
    int line = 0;  // joint lines in the current key
    const Joint identity;
    while (in.nextLine()) {
        const auto& f = in.fields();
        if (f.empty()) continue;
        if (f[0] == "key") {
            if (f.size() < 2 || f.size() > 3) in.fail("expected " + std::string(kKeyForm));
            const float t = in.parseFloat(f[1], "key time");
            if (haveKey && !(t > time))
                in.fail("key time " + shortest(t) + " is not after the previous key's " + shortest(time) +
                        " (key times strictly increase)");
            time = t;
            interpolation = f.size() == 3 ? parseInterpolation(in, f[2]) : Interpolation::Spline;
            haveKey = true;
            line = 0;
            continue;
        }
        if (!haveKey) in.fail("a joint line before the first " + std::string(kKeyForm) + " line");
        if (skeleton && line == skeleton->size())
            in.fail("more joint lines at key " + shortest(time) + " than the skeleton's " +
                    std::to_string(skeleton->size()) + " joints");
        JointKey key{time, interpolation, {}, {}};
        key.value = parsePoseLine(in, f, skeleton ? skeleton->joint(line) : identity, &key.given);
        if (static_cast<int>(perJoint.size()) <= line) perJoint.resize(static_cast<std::size_t>(line) + 1);
        perJoint[line].push_back(key);
        ++line;
    }
    if (!haveKey) throw InputError(source, 0, "no " + std::string(kKeyForm) + " line: not a keyframe file");

    Clip clip;
    clip.name = std::filesystem::path(source).stem().string();
    clip.duration = std::max(0.0f, time);
    for (int j = 0; j < static_cast<int>(perJoint.size()); ++j) {
        if (perJoint[j].empty()) continue;
        JointTrack track = trackOf(j, perJoint[j], skeleton ? skeleton->joint(j) : identity, skeleton != nullptr);
        if (!track.rotation.empty() || !track.translation.empty() || !track.scale.empty()) clip.tracks.push_back(std::move(track));
    }
    return clip;
}

Clip readKeys(const std::string& path, const Skeleton* skeleton) { return parseKeys(readTextFile(path), path, skeleton); }

std::string formatKeys(const Clip& clip, const Skeleton& skeleton) {
    if (const std::string problem = clipProblem(clip, skeleton.size()); !problem.empty())
        throw std::invalid_argument(problem);
    // Every key time, with the joints keyed then and the first keyed channel's interpolation.
    struct KeyLine {
        int lastJoint = -1;
        Interpolation interpolation = Interpolation::Spline;
        bool haveInterpolation = false;
    };
    std::map<float, KeyLine> keys;
    for (const JointTrack& t : clip.tracks) {
        const auto note = [&](const auto& channel) {
            for (int i = 0; i < channel.size(); ++i) {
                KeyLine& k = keys[channel.times[i]];
                k.lastJoint = std::max(k.lastJoint, t.joint);
                if (!k.haveInterpolation) {
                    const Interpolation how = i < static_cast<int>(channel.interpolation.size()) ? channel.interpolation[i]
                                                                                                 : Interpolation::Spline;
                    k.interpolation = how == Interpolation::Cubic ? Interpolation::Spline : how;
                    k.haveInterpolation = true;
                }
            }
        };
        note(t.rotation);
        note(t.translation);
        note(t.scale);
    }
    std::string out = "# marionette keys: clip '" + clip.name + "', " + std::to_string(keys.size()) +
                      " keys. 'key TIME [step|linear|spline]', then one line a joint in joint order:"
                      " rx ry rz (radians, R = Rz*Ry*Rx on the rest rotation) [t X Y Z] [s X Y Z]\n";
    std::vector<Vec3> angles(static_cast<std::size_t>(skeleton.size()), Vec3::Zero());  // each joint's last angles
    Pose pose;
    for (const auto& [time, key] : keys) {
        out += "key ";
        appendShortest(out, time);
        if (key.interpolation == Interpolation::Step) out += " step";
        if (key.interpolation == Interpolation::Linear) out += " linear";
        out += '\n';
        evaluateClip(clip, skeleton, time, pose);
        for (int j = 0; j <= key.lastJoint; ++j) {
            appendPoseLine(out, pose[j], skeleton.joint(j), angles[j], &angles[j]);
            out += "  # " + std::to_string(j) + " " + skeleton.joint(j).name + "\n";
        }
    }
    return out;
}

void writeKeys(const std::string& path, const Clip& clip, const Skeleton& skeleton) {
    writeFileAtomically(path, formatKeys(clip, skeleton));
}

}  // namespace marionette
