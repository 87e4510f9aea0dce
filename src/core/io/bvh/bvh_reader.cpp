#include "core/io/bvh/bvh_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "core/io/text_scanner.hpp"

namespace marionette {

namespace {

enum class Channel : unsigned char { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

bool sameWord(std::string_view a, std::string_view b) {
    return a.size() == b.size() &&
           std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) { return std::tolower((unsigned char)x) == std::tolower((unsigned char)y); });
}

bool parseChannel(std::string_view word, Channel& out) {
    static const char* const kNames[] = {"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
    for (int i = 0; i < 6; ++i)
        if (sameWord(word, kNames[i])) {
            out = static_cast<Channel>(i);
            return true;
        }
    return false;
}

struct BvhJoint {
    std::string name;
    int parent = -1;
    int line = 0;
    bool endSite = false, haveOffset = false;
    Vec3 offset = Vec3::Zero();
    std::vector<Channel> channels;
    int firstValue = 0;  // its channels' column in a frame line
};

// The hierarchy's tokens, across lines (a joint may be written on one line or many).
class Tokens {
public:
    explicit Tokens(TextScanner& in) : in_(in) {}
    bool next(std::string_view& token) {
        while (!fields_ || at_ >= fields_->size()) {
            if (!in_.nextLine()) return false;
            fields_ = &in_.fields();
            at_ = 0;
        }
        token = (*fields_)[at_++];
        return true;
    }
    std::string_view expect(const char* what) {
        std::string_view t;
        if (!next(t)) throw InputError(in_.source(), 0, std::string("the file ends where ") + what + " should be");
        return t;
    }
    // The rest of the current line up to a "{": a joint's name (names may hold spaces).
    // The tokens after the "{" stay for next().
    std::string restOfLine(bool& braceFollows) {
        std::string name;
        braceFollows = false;
        while (fields_ && at_ < fields_->size()) {
            const std::string_view t = (*fields_)[at_++];
            if (t == "{") {
                braceFollows = true;
                break;
            }
            if (!name.empty()) name += ' ';
            name += t;
        }
        return name;
    }
    // Drops the rest of the line (after MOTION).
    void endLine() { fields_ = nullptr; }

private:
    TextScanner& in_;
    const std::vector<std::string_view>* fields_ = nullptr;
    std::size_t at_ = 0;
};

std::vector<BvhJoint> parseHierarchy(TextScanner& in, Tokens& tokens) {
    std::string_view t;
    if (!tokens.next(t)) throw InputError(in.source(), 0, "empty file: expected HIERARCHY");
    if (!sameWord(t, "HIERARCHY")) in.fail("expected HIERARCHY, got " + quoted(t));
    t = tokens.expect("ROOT");
    if (!sameWord(t, "ROOT")) in.fail("expected ROOT, got " + quoted(t));

    std::vector<BvhJoint> joints;
    std::vector<int> open;  // the joints whose { } we are inside
    const auto begin = [&](std::string name, bool endSite, bool braceFollows) {
        if (!endSite && name.empty()) in.fail("a joint without a name");
        BvhJoint j;
        j.parent = open.empty() ? -1 : open.back();
        j.endSite = endSite;
        j.line = in.lineNumber();
        j.name = endSite ? joints[j.parent].name + "_end" : std::move(name);
        if (!braceFollows) {
            const std::string_view brace = tokens.expect("'{'");
            if (brace != "{") in.fail("expected '{' after " + std::string(endSite ? "End Site" : "joint " + marionette::quoted(j.name)) + ", got " + quoted(brace));
        }
        open.push_back(static_cast<int>(joints.size()));
        joints.push_back(std::move(j));
    };
    bool brace = false;
    std::string rootName = tokens.restOfLine(brace);
    begin(std::move(rootName), false, brace);
    int values = 0;
    while (!open.empty()) {
        t = tokens.expect("'}'");
        BvhJoint& j = joints[open.back()];
        if (sameWord(t, "OFFSET")) {
            if (j.haveOffset) in.fail("a second OFFSET for " + marionette::quoted(j.name));
            for (int a = 0; a < 3; ++a) j.offset[a] = in.parseFloat(tokens.expect("an OFFSET number"), "OFFSET");
            j.haveOffset = true;
        } else if (sameWord(t, "CHANNELS")) {
            if (j.endSite) in.fail("an End Site has no channels");
            if (!j.channels.empty()) in.fail("a second CHANNELS for " + marionette::quoted(j.name));
            const std::int64_t n = in.parseInt(tokens.expect("the channel count"), "channel count");
            if (n < 0 || n > 6) in.fail("CHANNELS " + std::to_string(n) + ": a joint has 0 to 6 channels");
            for (std::int64_t c = 0; c < n; ++c) {
                const std::string_view word = tokens.expect("a channel name");
                Channel ch{};
                if (!parseChannel(word, ch))
                    in.fail(quoted(word) + " is not a channel (Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation)");
                if (std::find(j.channels.begin(), j.channels.end(), ch) != j.channels.end())
                    in.fail("channel " + quoted(word) + " given twice for " + marionette::quoted(j.name));
                j.channels.push_back(ch);
            }
            j.firstValue = values;
            values += static_cast<int>(n);
        } else if (sameWord(t, "JOINT")) {
            if (j.endSite) in.fail("an End Site has no joints below it");
            std::string name = tokens.restOfLine(brace);
            begin(std::move(name), false, brace);
        } else if (sameWord(t, "End")) {
            if (j.endSite) in.fail("an End Site has no joints below it");
            const std::string_view site = tokens.expect("Site");
            if (!sameWord(site, "Site")) in.fail("expected 'End Site', got 'End " + std::string(site) + "'");
            std::string rest = tokens.restOfLine(brace);
            if (!rest.empty()) in.fail("unexpected " + marionette::quoted(rest) + " after End Site");
            begin({}, true, brace);
        } else if (t == "}") {
            if (!j.haveOffset) throw InputError(in.source(), j.line, (j.endSite ? "End Site of " + marionette::quoted(j.name) : "joint " + marionette::quoted(j.name)) + " has no OFFSET");
            open.pop_back();
        } else {
            in.fail("unexpected " + quoted(t) + " in the hierarchy (OFFSET, CHANNELS, JOINT, End Site or '}')");
        }
    }
    t = tokens.expect("MOTION");
    if (sameWord(t, "ROOT")) in.fail("a second ROOT: one skeleton per file");
    if (!sameWord(t, "MOTION")) in.fail("expected MOTION after the hierarchy, got " + quoted(t));
    tokens.endLine();
    return joints;
}

// The value of "Frames: N" or "Frame Time: T" (a lone ':' field is fine too).
std::string_view motionHeader(const TextScanner& in, const std::vector<std::string_view>& f, const char* label) {
    std::string head;
    for (std::size_t i = 0; i + 1 < f.size(); ++i) {
        if (f[i] != ":" && !head.empty()) head += ' ';
        head += f[i];
    }
    if (f.size() < 2 || !sameWord(head, label)) in.fail(std::string("expected '") + label + " ...', got " + quoted(in.line()));
    return f.back();
}

bool nextNonBlank(TextScanner& in) {
    while (in.nextLine())
        if (!in.fields().empty()) return true;
    return false;
}

}  // namespace

BvhMotion parseBvh(std::string_view text, const std::string& source) {
    TextScanner in(text, source);
    Tokens tokens(in);
    std::vector<BvhJoint> joints = parseHierarchy(in, tokens);

    if (!nextNonBlank(in)) throw InputError(source, 0, "the file ends where 'Frames: N' should be");
    const std::int64_t frameCount = in.parseInt(motionHeader(in, in.fields(), "Frames:"), "Frames");
    if (frameCount < 0 || frameCount > 100'000'000) in.fail("Frames: " + std::to_string(frameCount) + " is not a frame count");
    const auto frames = static_cast<int>(frameCount);
    if (!nextNonBlank(in)) throw InputError(source, 0, "the file ends where 'Frame Time: SECONDS' should be");
    const float frameTime = in.parseFloat(motionHeader(in, in.fields(), "Frame Time:"), "Frame Time");
    if (!(frameTime > 0)) in.fail("Frame Time must be positive, got " + std::string(in.fields().back()));

    BvhMotion m;
    m.frames = frames;
    m.frameTime = frameTime;
    m.clip.name = std::filesystem::path(source).stem().string();
    std::vector<int> trackOf(joints.size(), -1);
    int values = 0;
    for (std::size_t j = 0; j < joints.size(); ++j) {
        values += static_cast<int>(joints[j].channels.size());
        if (joints[j].channels.empty()) continue;
        trackOf[j] = static_cast<int>(m.clip.tracks.size());
        m.clip.tracks.push_back({});
        m.clip.tracks.back().joint = static_cast<int>(j);
    }

    std::vector<double> row(static_cast<std::size_t>(values));
    int frame = 0;
    while (nextNonBlank(in)) {
        if (frame == frames) in.fail("more frame lines than 'Frames: " + std::to_string(frames) + "'");
        const auto& f = in.fields();
        if (static_cast<int>(f.size()) != values)
            in.fail("frame " + std::to_string(frame) + " has " + std::to_string(f.size()) + " numbers, but the hierarchy has " +
                    std::to_string(values) + " channels");
        for (int v = 0; v < values; ++v) row[v] = in.parseFloat(f[v], "channel value");
        const auto time = static_cast<float>(frame * double(frameTime));
        if (frame > 0 && !(time > static_cast<float>((frame - 1) * double(frameTime))))
            in.fail("frame " + std::to_string(frame) + "'s time is not after the previous frame's (Frame Time too small for so many frames)");
        for (std::size_t j = 0; j < joints.size(); ++j) {
            if (trackOf[j] < 0) continue;
            const BvhJoint& bj = joints[j];
            JointTrack& track = m.clip.tracks[trackOf[j]];
            Eigen::Quaterniond r = Eigen::Quaterniond::Identity();
            Vec3 t = bj.offset;
            bool positioned = false, rotated = false;
            for (std::size_t c = 0; c < bj.channels.size(); ++c) {
                const double value = row[bj.firstValue + c];
                const int axis = static_cast<int>(bj.channels[c]) % 3;
                if (bj.channels[c] <= Channel::Zposition) {
                    t[axis] = static_cast<float>(value);
                    positioned = true;
                } else {
                    r = r * Eigen::Quaterniond(Eigen::AngleAxisd(value * (std::numbers::pi / 180.0), Eigen::Vector3d::Unit(axis)));
                    rotated = true;
                }
            }
            if (rotated) {
                track.rotation.times.push_back(time);
                track.rotation.values.push_back(r.normalized().cast<float>());
                track.rotation.interpolation.push_back(Interpolation::Linear);
            }
            if (positioned) {
                track.translation.times.push_back(time);
                track.translation.values.push_back(t);
                track.translation.interpolation.push_back(Interpolation::Linear);
            }
        }
        ++frame;
    }
    if (frame < frames)
        throw InputError(source, 0, "'Frames: " + std::to_string(frames) + "' but the file has " +
                                                      std::to_string(frame) + " frame lines");
    m.clip.duration = frames > 0 ? static_cast<float>((frames - 1) * double(frameTime)) : 0.0f;

    // The rest pose: the OFFSETs without rotation, but a joint with position channels rests
    // where frame 0 puts it. A mocap root's OFFSET is usually 0 with the hips' height in its
    // channels; resting there would sink the rest pose's feet through the floor, and root
    // motion (retargeting, the floor under a stick figure) is measured from the rest.
    std::vector<Joint> rig(joints.size());
    std::vector<int> lines(joints.size());
    for (std::size_t j = 0; j < joints.size(); ++j) {
        rig[j].name = joints[j].name;
        rig[j].parent = joints[j].parent;
        rig[j].rest.translation = joints[j].offset;
        lines[j] = joints[j].line;
        if (trackOf[j] >= 0 && !m.clip.tracks[trackOf[j]].translation.empty())
            rig[j].rest.translation = m.clip.tracks[trackOf[j]].translation.values.front();
    }
    m.skeleton = Skeleton::fromJoints(std::move(rig), source, lines);
    return m;
}

BvhMotion readBvh(const std::string& path) { return parseBvh(readTextFile(path), path); }

}  // namespace marionette
