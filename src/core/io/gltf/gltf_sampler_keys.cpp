#include "core/io/gltf/gltf_sampler_keys.hpp"

#include <cmath>
#include <limits>

#include "core/anim/spline_tangent.hpp"
#include "core/anim/track_segment.hpp"
#include "core/io/gltf/gltf_rotation_resampling.hpp"

namespace marionette::gltf {

namespace {

void push(std::vector<float>& out, const Vec3& v) { out.insert(out.end(), {v.x(), v.y(), v.z()}); }
void push(std::vector<float>& out, const Quat& q) { out.insert(out.end(), {q.x(), q.y(), q.z(), q.w()}); }

// The largest float below `time`: a step's hold key, with no float time between it and the next key.
float justBefore(float time) { return std::nextafter(time, -std::numeric_limits<float>::infinity()); }

// What the segments (not the last key, which starts none) use.
struct Kinds {
    bool allStep = true, allLinear = true, allCubic = true, anyCurve = false;
};
template <class T>
Kinds kindsOf(const Keyframes<T>& keys) {
    Kinds k;
    for (int i = 0; i + 1 < keys.size(); ++i) {
        const Interpolation how = interpolationOf(keys, i);
        k.allStep = k.allStep && how == Interpolation::Step;
        k.allLinear = k.allLinear && how == Interpolation::Linear;
        k.allCubic = k.allCubic && how == Interpolation::Cubic;
        k.anyCurve = k.anyCurve || how == Interpolation::Spline || how == Interpolation::Cubic;
    }
    return k;
}

// Step and linear segments as LINEAR keys (translation and scale).
SamplerKeys linearKeys(const Keyframes<Vec3>& keys) {
    SamplerKeys s;
    for (int i = 0; i < keys.size(); ++i) {
        s.times.push_back(keys.times[std::size_t(i)]);
        push(s.values, keys.values[std::size_t(i)]);
        if (i + 1 < keys.size() && interpolationOf(keys, i) == Interpolation::Step) {
            const float hold = justBefore(keys.times[std::size_t(i) + 1]);
            if (hold > keys.times[std::size_t(i)]) {
                s.times.push_back(hold);
                push(s.values, keys.values[std::size_t(i)]);
            }
        }
    }
    return s;
}

// Every kind of segment as one CUBICSPLINE: each key's out-tangent and the next key's
// in-tangent come from the segment between them.
SamplerKeys hermiteKeys(const Keyframes<Vec3>& keys) {
    std::vector<float> times;
    std::vector<Vec3> in, value, out;
    auto key = [&](float t, const Vec3& v, const Vec3& arriving) {
        times.push_back(t);
        value.push_back(v);
        in.push_back(arriving);
        out.push_back(Vec3::Zero());
    };
    Vec3 arriving = Vec3::Zero();
    const int n = keys.size();
    for (int i = 0; i < n; ++i) {
        const Vec3& p = keys.values[std::size_t(i)];
        key(keys.times[std::size_t(i)], p, arriving);
        if (i + 1 == n) break;
        const double length = double(keys.times[std::size_t(i) + 1]) - double(keys.times[std::size_t(i)]);
        switch (interpolationOf(keys, i)) {
        case Interpolation::Step: {
            arriving = Vec3::Zero();  // the hold is flat, and nothing plays between it and the next key
            const float hold = justBefore(keys.times[std::size_t(i) + 1]);
            if (hold > keys.times[std::size_t(i)]) key(hold, p, Vec3::Zero());
            break;
        }
        case Interpolation::Linear:
            out.back() = ((keys.values[std::size_t(i) + 1] - p).cast<double>() / length).cast<float>();
            arriving = out.back();
            break;
        case Interpolation::Spline:
            out.back() = splineTangent(keys, i);
            arriving = splineTangent(keys, i + 1);
            break;
        case Interpolation::Cubic:
            out.back() = keys.outTangents[std::size_t(i)];
            arriving = keys.inTangents[std::size_t(i) + 1];
            break;
        }
    }
    SamplerKeys s;
    s.interpolation = "CUBICSPLINE";
    s.times = std::move(times);
    for (std::size_t k = 0; k < s.times.size(); ++k) {
        push(s.values, in[k]);
        push(s.values, value[k]);
        push(s.values, out[k]);
    }
    return s;
}

}  // namespace

SamplerKeys samplerKeys(const Keyframes<Vec3>& keys) {
    const Kinds k = kindsOf(keys);
    if (keys.size() == 1 || k.allStep) {
        SamplerKeys s;
        s.interpolation = keys.size() == 1 ? "LINEAR" : "STEP";
        s.times = keys.times;
        for (const Vec3& v : keys.values) push(s.values, v);
        return s;
    }
    return k.anyCurve ? hermiteKeys(keys) : linearKeys(keys);
}

SamplerKeys samplerKeys(const Keyframes<Quat>& keys) {
    const Kinds k = kindsOf(keys);
    SamplerKeys s;
    s.times = keys.times;
    if (keys.size() > 1 && k.allStep) {
        s.interpolation = "STEP";
        for (const Quat& q : keys.values) push(s.values, q.normalized());
        return s;
    }
    if (keys.size() > 1 && k.allCubic) {
        // The keys' components and tangents as they are: the same component-wise Hermite.
        s.interpolation = "CUBICSPLINE";
        for (int i = 0; i < keys.size(); ++i) {
            push(s.values, keys.inTangents[std::size_t(i)]);
            push(s.values, keys.values[std::size_t(i)].normalized());
            push(s.values, keys.outTangents[std::size_t(i)]);
        }
        return s;
    }
    // Linear and step segments come out exact; spline and cubic ones are resampled.
    ResampledRotation r = resampleAsSlerp(keys);
    s.interpolation = "LINEAR";
    s.times = std::move(r.times);
    for (const Quat& q : r.values) push(s.values, q);
    s.resampled = r.resampled;
    s.maxMeasuredError = r.maxMeasuredError;
    return s;
}

}  // namespace marionette::gltf
