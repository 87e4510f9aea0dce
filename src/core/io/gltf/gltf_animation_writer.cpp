#include "core/io/gltf/gltf_animation_writer.hpp"

#include <map>
#include <stdexcept>

namespace marionette::gltf {

namespace {

const char* gltfInterpolation(Interpolation i) {
    switch (i) {
        case Interpolation::Step: return "STEP";
        case Interpolation::Linear: return "LINEAR";
        case Interpolation::Cubic: return "CUBICSPLINE";
        case Interpolation::Spline: break;
    }
    return nullptr;
}

// The one glTF interpolation of all the channel's keys, or nullptr when they have none.
template <class T>
const char* channelInterpolation(const Keyframes<T>& keys) {
    const Interpolation first = keys.interpolation.empty() ? Interpolation::Spline : keys.interpolation.front();
    for (Interpolation i : keys.interpolation)
        if (i != first) return nullptr;
    if (keys.interpolation.size() != keys.times.size()) return nullptr;
    if (first == Interpolation::Cubic && (keys.inTangents.size() != keys.times.size() || keys.outTangents.size() != keys.times.size()))
        return nullptr;
    return gltfInterpolation(first);
}

void push(std::vector<float>& out, const Vec3& v) { out.insert(out.end(), {v.x(), v.y(), v.z()}); }
void push(std::vector<float>& out, const Quat& q) { out.insert(out.end(), {q.x(), q.y(), q.z(), q.w()}); }

class AnimationWriter {
public:
    AnimationWriter(GltfBuilder& b, const std::string& clip) : b_(b), clip_(clip) {}

    template <class T>
    void channel(const Keyframes<T>& keys, int node, const char* path, Json& samplers, Json& channels) {
        if (keys.empty()) return;
        const char* interpolation = channelInterpolation(keys);
        if (!interpolation)
            throw std::runtime_error("clip '" + clip_ + "': the " + path + " keys of node " + std::to_string(node) +
                                     " use spline interpolation (or mix kinds), which glTF has no name for");
        for (float t : keys.times)
            if (t < 0.0f) throw std::runtime_error("clip '" + clip_ + "' has a key before time 0, which glTF does not allow");
        std::vector<float> values;
        const bool cubic = std::string(interpolation) == "CUBICSPLINE";
        for (int k = 0; k < keys.size(); ++k) {
            if (cubic) push(values, keys.inTangents[std::size_t(k)]);
            T value = keys.values[std::size_t(k)];
            if constexpr (std::is_same_v<T, Quat>) value.normalize();
            push(values, value);
            if (cubic) push(values, keys.outTangents[std::size_t(k)]);
        }
        constexpr int components = std::is_same_v<T, Quat> ? 4 : 3;
        const int sampler = static_cast<int>(samplers.size());
        samplers.push_back({{"input", times(keys.times)},
                            {"interpolation", interpolation},
                            {"output", b_.addFloats(values, components, components == 4 ? "VEC4" : "VEC3", 0, false)}});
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
    std::string clip_;
    std::map<std::vector<float>, int> inputs_;
};

}  // namespace

void writeAnimations(GltfBuilder& b, const std::vector<ClipPtr>& clips, const std::vector<int>& nodeOfJoint, const Skeleton*) {
    for (const ClipPtr& clip : clips) {
        AnimationWriter writer(b, clip->name);
        Json samplers = Json::array(), channels = Json::array();
        for (const JointTrack& track : clip->tracks) {
            if (track.joint < 0 || track.joint >= int(nodeOfJoint.size()))
                throw std::runtime_error("clip '" + clip->name + "' animates joint " + std::to_string(track.joint) +
                                         ", which the character does not have");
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
