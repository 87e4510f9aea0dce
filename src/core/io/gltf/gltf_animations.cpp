#include "core/io/gltf/gltf_animations.hpp"

#include <cmath>
#include <map>

namespace marionette::gltf {

namespace {

Interpolation interpolationOf(const Document& doc, const std::string& name, const std::string& at) {
    if (name.empty() || name == "LINEAR") return Interpolation::Linear;
    if (name == "STEP") return Interpolation::Step;
    if (name == "CUBICSPLINE") return Interpolation::Cubic;
    fail(doc.source, at + "/interpolation", "'" + name + "' is not LINEAR, STEP or CUBICSPLINE");
}

// The sampler's key times: finite and increasing, as the spec requires.
std::vector<float> keyTimes(const Document& doc, const Accessors& accessors, int input, const std::string& at) {
    AccessorUse use;
    use.where = at + "/input";
    use.type = TINYGLTF_TYPE_SCALAR;
    use.allowUnsignedByte = use.allowUnsignedShort = use.allowUnsignedInt = use.allowSigned = false;
    std::vector<float> times;
    accessors.readFloats(input, use, times);
    for (std::size_t k = 0; k < times.size(); ++k) {
        if (!std::isfinite(times[k]))
            fail(doc.source, pointer("accessors", input), "key time " + std::to_string(k) + " is not finite");
        if (k > 0 && !(times[k] > times[k - 1]))
            fail(doc.source, pointer("accessors", input),
                 "key times must increase, but key " + std::to_string(k) + " (" + std::to_string(times[k]) +
                     " s) does not come after key " + std::to_string(k - 1) + " (" + std::to_string(times[k - 1]) + " s)");
    }
    return times;
}

template <class T>
void fill(Keyframes<T>& keys, std::vector<float> times, Interpolation interp, const std::vector<T>& values) {
    const std::size_t n = times.size();
    keys.times = std::move(times);
    keys.interpolation.assign(n, interp);
    if (interp == Interpolation::Cubic) {
        // Each key is (in-tangent, value, out-tangent).
        keys.inTangents.resize(n);
        keys.values.resize(n);
        keys.outTangents.resize(n);
        for (std::size_t k = 0; k < n; ++k) {
            keys.inTangents[k] = values[3 * k];
            keys.values[k] = values[3 * k + 1];
            keys.outTangents[k] = values[3 * k + 2];
        }
    } else {
        keys.values = values;
    }
}

}  // namespace

std::vector<ClipPtr> readClips(const Document& doc, const Accessors& accessors, const std::vector<int>& jointOfNode,
                               ClipReport& report) {
    const tinygltf::Model& m = doc.model;
    std::vector<ClipPtr> clips;
    for (std::size_t a = 0; a < m.animations.size(); ++a) {
        const tinygltf::Animation& anim = m.animations[a];
        const std::string aat = pointer("animations", int(a));
        auto clip = std::make_shared<Clip>();
        clip->name = anim.name.empty() ? "animation " + std::to_string(a) : anim.name;
        std::map<int, std::size_t> trackOfJoint;
        std::map<std::pair<int, std::string>, std::size_t> seen;  // (node, path) -> channel
        for (std::size_t c = 0; c < anim.channels.size(); ++c) {
            const tinygltf::AnimationChannel& ch = anim.channels[c];
            const std::string cat = aat + "/channels/" + std::to_string(c);
            if (ch.target_node < 0) continue;  // a channel for an extension's target
            if (ch.target_node >= int(m.nodes.size()))
                fail(doc.source, cat + "/target/node", "node " + std::to_string(ch.target_node) + " does not exist");
            const std::string& path = ch.target_path;
            if (path == "weights") {
                ++report.morphChannels;
                continue;
            }
            if (path != "translation" && path != "rotation" && path != "scale")
                fail(doc.source, cat + "/target/path", "'" + path + "' is not translation, rotation, scale or weights");
            if (!seen.emplace(std::make_pair(ch.target_node, path), c).second)
                fail(doc.source, cat, "a second channel for the " + path + " of node " + std::to_string(ch.target_node) +
                                          " (channel " + std::to_string(seen[{ch.target_node, path}]) + " has it)");
            if (ch.sampler < 0 || ch.sampler >= int(anim.samplers.size()))
                fail(doc.source, cat + "/sampler", "sampler " + std::to_string(ch.sampler) + " does not exist");
            const int joint = jointOfNode[std::size_t(ch.target_node)];
            if (joint < 0) {
                ++report.skippedChannels;
                continue;
            }
            const tinygltf::AnimationSampler& s = anim.samplers[std::size_t(ch.sampler)];
            const std::string sat = aat + "/samplers/" + std::to_string(ch.sampler);
            const Interpolation interp = interpolationOf(doc, s.interpolation, sat);
            std::vector<float> times = keyTimes(doc, accessors, s.input, sat);
            const std::size_t perKey = interp == Interpolation::Cubic ? 3 : 1;

            AccessorUse use;
            use.where = sat + "/output";
            use.type = path == "rotation" ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3;
            use.allowUnsignedInt = false;
            if (path != "rotation") use.allowUnsignedByte = use.allowUnsignedShort = use.allowSigned = false;
            std::vector<float> raw;
            accessors.readFloats(s.output, use, raw);
            const std::size_t comps = path == "rotation" ? 4 : 3;
            if (raw.size() != times.size() * perKey * comps)
                fail(doc.source, pointer("accessors", s.output),
                     "has " + std::to_string(raw.size() / comps) + " values for " + std::to_string(times.size()) + " keys" +
                         (perKey == 3 ? " (CUBICSPLINE needs 3 a key: in-tangent, value, out-tangent)" : ""));
            for (float f : raw)
                if (!std::isfinite(f)) fail(doc.source, pointer("accessors", s.output), "holds a value that is not finite");

            auto [it, added] = trackOfJoint.emplace(joint, clip->tracks.size());
            if (added) clip->tracks.emplace_back().joint = joint;
            JointTrack& track = clip->tracks[it->second];
            if (!times.empty()) clip->duration = std::max(clip->duration, times.back());
            if (path == "rotation") {
                std::vector<Quat> q(raw.size() / 4);
                for (std::size_t k = 0; k < q.size(); ++k) q[k] = Quat(raw[4 * k + 3], raw[4 * k], raw[4 * k + 1], raw[4 * k + 2]);
                // Values are rotations; a CUBICSPLINE's tangents are derivatives and stay as they are.
                for (std::size_t k = 0; k < q.size(); ++k) {
                    if (perKey == 3 && k % 3 != 1) continue;
                    // Components near the float limit overflow the norm to infinity, and
                    // normalizing would then give a zero quaternion: bring them to 1 first.
                    const float largest = q[k].coeffs().cwiseAbs().maxCoeff();
                    if (largest > 1.0f) q[k].coeffs() /= largest;
                    if (!(q[k].norm() > 1e-6f))
                        fail(doc.source, pointer("accessors", s.output), "rotation key " + std::to_string(k / perKey) + " is a zero quaternion");
                    q[k].normalize();
                }
                fill(track.rotation, std::move(times), interp, q);
            } else {
                std::vector<Vec3> v(raw.size() / 3);
                for (std::size_t k = 0; k < v.size(); ++k) v[k] = Vec3(raw[3 * k], raw[3 * k + 1], raw[3 * k + 2]);
                fill(path == "translation" ? track.translation : track.scale, std::move(times), interp, v);
            }
        }
        clips.push_back(std::move(clip));
    }
    return clips;
}

}  // namespace marionette::gltf
