#include "core/io/assimp/assimp_animations.hpp"

#include <assimp/scene.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace marionette::assimp {

namespace {

// Assimp leaves mTicksPerSecond 0 when the file states no rate; its own viewer and most
// engines then take 25 ticks a second.
constexpr double kDefaultTicksPerSecond = 25.0;

std::string quoted(const std::vector<std::string>& names) {
    std::string s;
    for (std::size_t i = 0; i < names.size() && i < 8; ++i) s += (i ? ", '" : "'") + names[i] + "'";
    if (names.size() > 8) s += " and " + std::to_string(names.size() - 8) + " more";
    return s;
}

bool finite(const Vec3& v) { return v.allFinite(); }

struct ChannelReader {
    const std::string& source;
    const std::string& clipName;
    const std::string& node;
    double ticksPerSecond;
    int dropped = 0;  // keys that do not come after the previous key
    float lastTime = 0.0f;

    [[noreturn]] void refuse(const char* channel, unsigned key, const std::string& what) const {
        throw InputError(source, 0, "animation '" + clipName + "', node '" + node + "': " + channel + " key " + std::to_string(key) + " " + what);
    }

    template <class T>
    void add(Keyframes<T>& keys, const char* channel, unsigned k, double ticks, const T& value) {
        const double seconds = ticks / ticksPerSecond;
        if (!std::isfinite(seconds)) refuse(channel, k, "has a time that is not finite");
        const float t = float(seconds);
        if (!keys.times.empty() && !(t > keys.times.back())) {
            ++dropped;  // Assimp's own evaluation would never reach it either
            return;
        }
        keys.times.push_back(t);
        keys.values.push_back(value);
        keys.interpolation.push_back(Interpolation::Linear);
        lastTime = std::max(lastTime, t);
    }
};

// Assimp 5.2's Collada importer names every animation ROOT_NAME, where NAME is the path of
// <animation> names down to the one with the channels (joined by '_') and ROOT, by a quirk,
// is again the first top-level animation's name: a file's "Walk" and "Kick" come out as
// "Walk_Walk" and "Walk_Kick". This takes ROOT_ off again, so clips are named as in the
// file: ROOT is the P for which the first name is P_P or starts with P_P_ (the longest such
// P), and only when every name starts with P_.
void undoColladaRootPrefix(std::vector<std::string>& names) {
    if (names.empty()) return;
    const std::string& first = names.front();
    std::string root;
    for (std::size_t l = 1; l < first.size(); ++l) {
        if (first[l] != '_') continue;
        const std::string p = first.substr(0, l), rest = first.substr(l + 1);
        if (rest == p || rest.rfind(p + "_", 0) == 0) root = p;
    }
    if (root.empty()) return;
    for (const std::string& n : names)
        if (n.rfind(root + "_", 0) != 0) return;
    for (std::string& n : names) n.erase(0, root.size() + 1);
}

}  // namespace

std::vector<ClipPtr> readAnimations(const aiScene& scene, const std::string& source,
                                    const std::function<int(const std::string&)>& jointOfNode,
                                    const RootConversion& root, const std::string& format,
                                    std::vector<std::string>& warnings) {
    std::vector<std::string> names;
    for (unsigned a = 0; a < scene.mNumAnimations; ++a)
        names.push_back(scene.mAnimations[a]->mName.length ? scene.mAnimations[a]->mName.C_Str() : "animation " + std::to_string(a));
    if (format == "dae") undoColladaRootPrefix(names);
    std::vector<ClipPtr> clips;
    for (unsigned a = 0; a < scene.mNumAnimations; ++a) {
        const aiAnimation& anim = *scene.mAnimations[a];
        const double tps = anim.mTicksPerSecond > 0 && std::isfinite(anim.mTicksPerSecond) ? anim.mTicksPerSecond
                                                                                            : kDefaultTicksPerSecond;
        auto clip = std::make_shared<Clip>();
        clip->name = names[a];
        const double duration = anim.mDuration / tps;
        clip->duration = std::isfinite(duration) && duration > 0 ? float(duration) : 0.0f;
        std::vector<std::string> unknown, notJoints, twice;
        std::vector<char> driven;
        int dropped = 0;
        for (unsigned ch = 0; ch < anim.mNumChannels; ++ch) {
            const aiNodeAnim& na = *anim.mChannels[ch];
            const std::string node = na.mNodeName.C_Str();
            const int joint = jointOfNode(node);
            if (joint == kNoSuchNode) {
                unknown.push_back(node);
                continue;
            }
            if (joint < 0) {
                notJoints.push_back(node);
                continue;
            }
            if (std::size_t(joint) >= driven.size()) driven.resize(std::size_t(joint) + 1, 0);
            if (driven[std::size_t(joint)]) {
                twice.push_back(node);  // Assimp's evaluation takes the first channel of a node
                continue;
            }
            driven[std::size_t(joint)] = 1;
            const bool convert = joint == root.joint;
            ChannelReader r{source, clip->name, node, tps};
            JointTrack track;
            track.joint = joint;
            for (unsigned k = 0; k < na.mNumPositionKeys; ++k) {
                const aiVector3D& v = na.mPositionKeys[k].mValue;
                Vec3 t(v.x, v.y, v.z);
                if (!finite(t)) r.refuse("position", k, "is not finite");
                if (convert) t = root.linear * t;
                r.add(track.translation, "position", k, na.mPositionKeys[k].mTime, t);
            }
            for (unsigned k = 0; k < na.mNumRotationKeys; ++k) {
                const aiQuaternion& q = na.mRotationKeys[k].mValue;
                Quat rot(q.w, q.x, q.y, q.z);
                if (!rot.coeffs().allFinite()) r.refuse("rotation", k, "is not finite");
                if (!(rot.norm() > 1e-12f)) r.refuse("rotation", k, "is a zero quaternion");
                rot.normalize();
                if (convert) rot = (root.rotation * rot).normalized();
                r.add(track.rotation, "rotation", k, na.mRotationKeys[k].mTime, rot);
            }
            for (unsigned k = 0; k < na.mNumScalingKeys; ++k) {
                const aiVector3D& v = na.mScalingKeys[k].mValue;
                Vec3 s(v.x, v.y, v.z);
                if (!finite(s)) r.refuse("scaling", k, "is not finite");
                if (convert) s *= root.scale;
                r.add(track.scale, "scaling", k, na.mScalingKeys[k].mTime, s);
            }
            dropped += r.dropped;
            clip->duration = std::max(clip->duration, r.lastTime);
            clip->tracks.push_back(std::move(track));
        }
        const std::string what = source + ": animation '" + clip->name + "': ";
        if (!unknown.empty())
            warnings.push_back(what + "channels for nodes the scene does not have, left out: " + quoted(unknown));
        if (!notJoints.empty())
            warnings.push_back(what + "channels for nodes outside the skeleton (meshes, other objects), left out: " +
                               quoted(notJoints));
        if (!twice.empty()) warnings.push_back(what + "a second channel for a node, left out (the first one plays): " + quoted(twice));
        if (anim.mNumMeshChannels + anim.mNumMorphMeshChannels > 0)
            warnings.push_back(what + "mesh and morph target channels are not read (only node channels)");
        if (dropped > 0)
            warnings.push_back(what + std::to_string(dropped) +
                               " keys that do not come after the previous key of their channel, left out");
        clips.push_back(std::move(clip));
    }
    return clips;
}

}  // namespace marionette::assimp
