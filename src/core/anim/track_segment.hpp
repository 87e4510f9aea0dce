// One key segment of a channel, from key i to key i + 1, as a cubic in u = (t - t_i) / (t_{i+1} - t_i):
// every interpolation (step, linear, spline, cubic) becomes the same few multiply-adds, built
// once per segment (here) and evaluated many times (the sampling job, the curve editor).
//
// Translation and scale: value(u) = ((c3 u + c2) u + c1) u + c0.
//   step: c0 = p_i.  linear: c0 + u (p_{i+1} - p_i).  spline: the cubic Hermite with
//   Catmull-Rom tangents on non-uniform knots, m_i = (p_{i+1} - p_{i-1}) / (t_{i+1} - t_{i-1}),
//   one-sided at the ends, m_0 = (p_1 - p_0) / (t_1 - t_0).  cubic: Hermite with the file's tangents.
//
// Rotation: value(u) = q_i * Exp(v(u)) with v(u) = ((c3 u + c2) u + c1) u in q_i's chart
// (rotation_chart.hpp):
//   step: v = 0.  linear: v = u Log(q_i^-1 q_{i+1}), exactly shortest-path slerp.
//   spline: the Hermite from v(0) = 0 to v(1) = Log(q_i^-1 q_{i+1}) whose end velocities are
//   the keys' Catmull-Rom angular velocities, w_i = (Log(q_i^-1 q_{i+1}) - Log(q_i^-1 q_{i-1}))
//   / (t_{i+1} - t_{i-1}) (one-sided at the ends), the one at key i+1 carried into q_i's chart
//   by J_r^-1. Each segment thus leaves a key with the angular velocity the next one arrives
//   with: C1. About one fixed axis every term is parallel to it and the segment is exactly
//   the scalar spline of the angle (while consecutive keys are less than half a turn apart:
//   a rotation key holds no count of turns).
//   cubic (glTF CUBICSPLINE): component-wise Hermite on the quaternions, normalized.
//
// The last key's segment holds its value (u stays 0), and so does the first before its time.
#pragma once

#include "core/anim/clip.hpp"

namespace marionette {

struct Vec3Segment {
    float start = 0;       // t_i
    float invLength = 0;   // 1 / (t_{i+1} - t_i); 0 for the last key's hold
    Vec3 c3 = Vec3::Zero(), c2 = Vec3::Zero(), c1 = Vec3::Zero(), c0 = Vec3::Zero();

    Vec3 at(float time) const;
};

struct QuatSegment {
    float start = 0, invLength = 0;
    bool componentwise = false;  // cubic: normalize(poly(u)) on the coefficients (x, y, z, w)
    Quat key = Quat::Identity(); // q_i (chart segments)
    Vec4 c3 = Vec4::Zero(), c2 = Vec4::Zero(), c1 = Vec4::Zero(), c0 = Vec4::Zero();

    Quat at(float time) const;
};

// The segment that starts at key i (0 <= i < keys.size()) of a valid channel (clip_check.hpp).
Vec3Segment makeSegment(const Keyframes<Vec3>& keys, int i);
QuatSegment makeSegment(const Keyframes<Quat>& keys, int i);

// A key's interpolation, spline where a channel gives none (the default of .keys files).
template <class T>
Interpolation interpolationOf(const Keyframes<T>& keys, int i) {
    return i < static_cast<int>(keys.interpolation.size()) ? keys.interpolation[i] : Interpolation::Spline;
}

inline float segmentParameter(float start, float invLength, float time) {
    const float u = (time - start) * invLength;
    return u < 0.0f ? 0.0f : (u > 1.0f ? 1.0f : u);
}

inline Vec3 Vec3Segment::at(float time) const {
    const float u = segmentParameter(start, invLength, time);
    return ((c3 * u + c2) * u + c1) * u + c0;
}

}  // namespace marionette
