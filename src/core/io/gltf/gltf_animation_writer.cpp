#include "core/io/gltf/gltf_animation_writer.hpp"

#include <map>
#include <stdexcept>

#include "core/anim/clip_check.hpp"
#include "core/io/gltf/gltf_sampler_keys.hpp"

namespace marionette::gltf {

namespace {

class AnimationWriter {
public:
    AnimationWriter(GltfBuilder& b, AnimationReport& report) : b_(b), report_(report) {}

    template <class T>
    void channel(const Keyframes<T>& keys, int node, const char* path, Json& samplers, Json& channels) {
        if (keys.empty()) return;
        const SamplerKeys s = samplerKeys(keys);
        if (s.resampled) {
            ++report_.resampledChannels;
            report_.keysIn += keys.size();
            report_.keysOut += static_cast<int>(s.times.size());
            report_.maxRotationError = std::max(report_.maxRotationError, s.maxMeasuredError);
        }
        constexpr int components = std::is_same_v<T, Quat> ? 4 : 3;
        const int sampler = static_cast<int>(samplers.size());
        samplers.push_back({{"input", times(s.times)},
                            {"interpolation", s.interpolation},
                            {"output", b_.addFloats(s.values, components, components == 4 ? "VEC4" : "VEC3", 0, false)}});
        channels.push_back({{"sampler", sampler}, {"target", {{"node", node}, {"path", path}}}});
    }

private:
    // Channels with the same key times share one input accessor.
    int times(const std::vector<float>& t) {
        auto found = inputs_.find(t);
        if (found != inputs_.end()) return found->second;
        const int accessor = b_.addFloats(t, 1, "SCALAR", 0, true);
        inputs_.emplace(t, accessor);
        return accessor;
    }

    GltfBuilder& b_;
    AnimationReport& report_;
    std::map<std::vector<float>, int> inputs_;
};

// One track per joint, in order of first appearance: a later track's channels replace an earlier one's.
std::vector<JointTrack> mergedTracks(const Clip& clip) {
    std::vector<JointTrack> tracks;
    std::map<int, std::size_t> trackOfJoint;
    for (const JointTrack& t : clip.tracks) {
        auto [it, added] = trackOfJoint.emplace(t.joint, tracks.size());
        if (added) {
            tracks.push_back(t);
            continue;
        }
        JointTrack& merged = tracks[it->second];
        if (!t.translation.empty()) merged.translation = t.translation;
        if (!t.rotation.empty()) merged.rotation = t.rotation;
        if (!t.scale.empty()) merged.scale = t.scale;
    }
    return tracks;
}

}  // namespace

void writeAnimations(GltfBuilder& b, const std::vector<ClipPtr>& clips, const std::vector<int>& nodeOfJoint,
                     AnimationReport* report) {
    AnimationReport local;
    AnimationReport& r = report ? *report : local;
    for (const ClipPtr& clip : clips) {
        const std::string problem = clipProblem(*clip, static_cast<int>(nodeOfJoint.size()));
        if (!problem.empty()) throw std::runtime_error("clip '" + clip->name + "': " + problem);
        for (const JointTrack& t : clip->tracks)
            for (const std::vector<float>* times : {&t.translation.times, &t.rotation.times, &t.scale.times})
                if (!times->empty() && times->front() < 0.0f)
                    throw std::runtime_error("clip '" + clip->name + "' has a key before time 0, which glTF does not allow");
        AnimationWriter writer(b, r);
        Json samplers = Json::array(), channels = Json::array();
        for (const JointTrack& track : mergedTracks(*clip)) {
            const int node = nodeOfJoint[std::size_t(track.joint)];
            writer.channel(track.translation, node, "translation", samplers, channels);
            writer.channel(track.rotation, node, "rotation", samplers, channels);
            writer.channel(track.scale, node, "scale", samplers, channels);
        }
        if (channels.empty()) continue;  // glTF has no empty animations
        b.append("animations", {{"name", clip->name}, {"channels", std::move(channels)}, {"samplers", std::move(samplers)}});
    }
}

}  // namespace marionette::gltf
