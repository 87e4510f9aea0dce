// Interpolation per key segment: keys met exactly, step and linear exact, the spline equal to
// an independent scalar Hermite with Catmull-Rom tangents on uneven knots (translations, and
// rotations about one fixed axis), the quaternion spline C1 for any keys, cubic = glTF's
// CUBICSPLINE formula, and the holds outside the keys.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "anim_test_support.hpp"
#include "core/anim/clip_evaluation.hpp"
#include "core/anim/rotation_chart.hpp"
#include "random_draws.hpp"

using namespace marionette;
using namespace marionette::test;

namespace {

const std::vector<float> kTimes = {0.0f, 0.3f, 1.25f, 1.4f, 2.9f, 3.0f};  // deliberately uneven

// The scalar spline, written out from its definition (in double), independent of the code.
double referenceSpline(const std::vector<float>& t, const std::vector<double>& p, double time) {
    const int n = static_cast<int>(t.size());
    if (time <= t[0]) return p[0];
    if (time >= t[n - 1]) return p[n - 1];
    int i = 0;
    while (!(time < t[i + 1])) ++i;
    auto m = [&](int k) {
        if (k == 0) return (p[1] - p[0]) / (double(t[1]) - t[0]);
        if (k == n - 1) return (p[n - 1] - p[n - 2]) / (double(t[n - 1]) - t[n - 2]);
        return (p[k + 1] - p[k - 1]) / (double(t[k + 1]) - t[k - 1]);
    };
    const double h = double(t[i + 1]) - t[i], s = (time - t[i]) / h;
    const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
    const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
    return h00 * p[i] + h10 * h * m(i) + h01 * p[i + 1] + h11 * h * m(i + 1);
}

std::vector<float> sampleTimes() {
    std::vector<float> out;
    for (float t = -0.5f; t <= 3.5f; t += 0.0137f) out.push_back(t);
    return out;
}

Keyframes<Vec3> translations(Interpolation how) {
    return keyframes<Vec3>(kTimes,
                           {Vec3(0, 0, 0), Vec3(1, -2, 0.5f), Vec3(1.5f, 3, -1), Vec3(-0.5f, 2, 2), Vec3(4, 0, 1), Vec3(4.2f, 0.1f, 0)},
                           how);
}

// Rotations about one fixed (not a coordinate) axis; consecutive keys under half a turn apart.
const std::vector<double> kAngles = {0.2, 1.1, -0.4, 0.9, 2.5, 2.0};
const Vec3 kAxis = Vec3(0.3f, -0.8f, 0.52f).normalized();

Keyframes<Quat> axisRotations(Interpolation how) {
    std::vector<Quat> q;
    for (double a : kAngles) q.emplace_back(Eigen::AngleAxisf(float(a), kAxis));
    return keyframes<Quat>(kTimes, q, how);
}

Keyframes<Quat> generalRotations(Interpolation how) {
    std::mt19937 rng(7);
    std::normal_distribution<float> g;
    std::vector<Quat> q;
    Quat current = Quat::Identity();
    for (std::size_t i = 0; i < kTimes.size(); ++i) {
        const Vec3 step = drawVec3(g, rng);
        current = current * Quat(Eigen::AngleAxisf(0.9f, step.normalized()));
        q.push_back(current);
    }
    return keyframes<Quat>(kTimes, q, how);
}

}  // namespace

TEST(Interpolation, KeysAreMetExactlyAtKeyTimes) {
    for (Interpolation how : {Interpolation::Step, Interpolation::Linear, Interpolation::Spline}) {
        const auto tk = translations(how);
        const auto rk = generalRotations(how);
        for (int i = 0; i < tk.size(); ++i) {
            EXPECT_LT((evaluateChannel(tk, kTimes[i]) - tk.values[i]).cwiseAbs().maxCoeff(), 1e-6f) << int(how) << " key " << i;
            EXPECT_LT(angleBetween(evaluateChannel(rk, kTimes[i]), rk.values[i]), 1e-6f) << int(how) << " key " << i;
        }
    }
}

TEST(Interpolation, HoldsTheFirstKeyBeforeAndTheLastAfter) {
    const auto tk = translations(Interpolation::Spline);
    const auto rk = generalRotations(Interpolation::Spline);
    for (float t : {-10.0f, -0.001f}) {
        EXPECT_EQ(evaluateChannel(tk, t), tk.values.front());
        EXPECT_LT(angleBetween(evaluateChannel(rk, t), rk.values.front()), 1e-7f);
    }
    for (float t : {3.0f, 3.001f, 100.0f}) {
        EXPECT_EQ(evaluateChannel(tk, t), tk.values.back());
        EXPECT_LT(angleBetween(evaluateChannel(rk, t), rk.values.back()), 1e-7f);
    }
}

TEST(Interpolation, StepHoldsEachKeyUntilTheNext) {
    const auto tk = translations(Interpolation::Step);
    const auto rk = generalRotations(Interpolation::Step);
    for (float t : sampleTimes()) {
        int i = 0;
        while (i + 1 < int(kTimes.size()) && t >= kTimes[i + 1]) ++i;
        EXPECT_EQ(evaluateChannel(tk, t), tk.values[i]) << t;
        EXPECT_LT(angleBetween(evaluateChannel(rk, t), rk.values[i]), 1e-7f) << t;
    }
}

TEST(Interpolation, LinearIsLerpAndShortestPathSlerp) {
    const auto tk = translations(Interpolation::Linear);
    auto rk = generalRotations(Interpolation::Linear);
    rk.values[2] = Quat(-rk.values[2].coeffs());  // the shorter arc whatever the sign
    for (float t : sampleTimes()) {
        const float c = std::clamp(t, kTimes.front(), kTimes.back());
        int i = 0;
        while (i + 2 < int(kTimes.size()) && c >= kTimes[i + 1]) ++i;
        const double s = (double(c) - kTimes[i]) / (double(kTimes[i + 1]) - kTimes[i]);
        const Eigen::Vector3d lerp = tk.values[i].cast<double>() + s * (tk.values[i + 1] - tk.values[i]).cast<double>();
        EXPECT_LT((evaluateChannel(tk, t).cast<double>() - lerp).cwiseAbs().maxCoeff(), 1e-6) << t;
        // Slerp from its textbook formula, on the shorter arc.
        Eigen::Vector4d a = rk.values[i].coeffs().cast<double>(), b = rk.values[i + 1].coeffs().cast<double>();
        if (a.dot(b) < 0) b = -b;
        const double omega = std::acos(std::min(1.0, a.dot(b)));
        const Eigen::Vector4d slerp = (std::sin((1 - s) * omega) * a + std::sin(s * omega) * b) / std::sin(omega);
        Quat expected;
        expected.coeffs() = slerp.cast<float>();
        EXPECT_LT(angleBetween(evaluateChannel(rk, t), expected), 2e-6f) << t;
    }
}

TEST(Interpolation, SplineTranslationIsTheScalarCatmullRomHermite) {
    const auto tk = translations(Interpolation::Spline);
    for (int axis = 0; axis < 3; ++axis) {
        std::vector<double> p;
        for (const Vec3& v : tk.values) p.push_back(v[axis]);
        for (float t : sampleTimes())
            EXPECT_NEAR(evaluateChannel(tk, t)[axis], referenceSpline(kTimes, p, t), 1e-5) << "axis " << axis << " t " << t;
    }
}

TEST(Interpolation, SplineRotationAboutOneAxisIsTheScalarSplineOfTheAngle) {
    const auto rk = axisRotations(Interpolation::Spline);
    for (float t : sampleTimes()) {
        const Quat expected(Eigen::AngleAxisf(float(referenceSpline(kTimes, kAngles, t)), kAxis));
        EXPECT_LT(angleBetween(evaluateChannel(rk, t), expected), 1e-5f) << t;
    }
}

TEST(Interpolation, SplineRotationAboutACoordinateAxisFromEulerAngles) {
    // What a .keys file with only rz set gives.
    std::vector<Quat> q;
    for (double a : kAngles) q.push_back(quatFromEulerXYZ(Vec3(0, 0, float(a))));
    const auto rk = keyframes<Quat>(kTimes, q, Interpolation::Spline);
    for (float t : sampleTimes()) {
        const Vec3 e = eulerXYZFromQuat(evaluateChannel(rk, t));
        EXPECT_NEAR(e.z(), referenceSpline(kTimes, kAngles, t), 1e-5) << t;
        EXPECT_NEAR(e.x(), 0.0f, 1e-6f);
        EXPECT_NEAR(e.y(), 0.0f, 1e-6f);
    }
}

TEST(Interpolation, SplineRotationIsC1AtEveryKey) {
    // The body angular velocity arriving at each inner key and the one leaving it agree, and
    // both are the key's Catmull-Rom velocity, (Log(q_k^-1 q_{k+1}) - Log(q_k^-1 q_{k-1})) /
    // (t_{k+1} - t_{k-1}). Without the J_r^-1 correction the arriving one would differ.
    const auto rk = generalRotations(Interpolation::Spline);
    const auto velocity = [&](double t) {  // central difference, in double from the float samples
        const double h = 2e-4;
        const Eigen::Quaterniond a = evaluateChannel(rk, float(t - h)).cast<double>(), b = evaluateChannel(rk, float(t + h)).cast<double>();
        return Vec3d(rotationLog(a.conjugate() * b) / (2 * h));
    };
    for (std::size_t k = 1; k + 1 < kTimes.size(); ++k) {
        const double t = kTimes[k], d = 1e-3;
        // One-sided limits, extrapolated linearly from two points on each side.
        const Vec3d before = 2 * velocity(t - d) - velocity(t - 2 * d);
        const Vec3d after = 2 * velocity(t + d) - velocity(t + 2 * d);
        const Eigen::Quaterniond q = rk.values[k].cast<double>();
        const Vec3d expected = (rotationLog(q.conjugate() * rk.values[k + 1].cast<double>()) -
                                rotationLog(q.conjugate() * rk.values[k - 1].cast<double>())) /
                               (double(kTimes[k + 1]) - kTimes[k - 1]);
        const double tolerance = 0.01 * std::max(1.0, expected.norm());
        EXPECT_LT((before - expected).norm(), tolerance) << "key " << k << " arriving " << before.transpose() << " vs " << expected.transpose();
        EXPECT_LT((after - expected).norm(), tolerance) << "key " << k << " leaving " << after.transpose() << " vs " << expected.transpose();
    }
}

TEST(Interpolation, SplineRotationPassesThroughTheShorterArc) {
    // q and -q are one key: the spline must not take the long way round.
    auto rk = axisRotations(Interpolation::Spline);
    auto flipped = rk;
    for (std::size_t i = 1; i < flipped.values.size(); i += 2) flipped.values[i] = Quat(-flipped.values[i].coeffs());
    for (float t : sampleTimes()) EXPECT_LT(angleBetween(evaluateChannel(rk, t), evaluateChannel(flipped, t)), 1e-5f) << t;
}

TEST(Interpolation, CubicIsGltfCubicSpline) {
    Keyframes<Vec3> tk = translations(Interpolation::Cubic);
    Keyframes<Quat> rk = generalRotations(Interpolation::Cubic);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-2, 2);
    const auto quatTangent = [&] {
        const float w = u(rng), x = u(rng), y = u(rng), z = u(rng);  // in this order (see random_draws.hpp)
        return Quat(0.3f * w, 0.3f * x, 0.3f * y, 0.3f * z);
    };
    for (std::size_t i = 0; i < kTimes.size(); ++i) {
        tk.inTangents.push_back(drawVec3(u, rng));
        tk.outTangents.push_back(drawVec3(u, rng));
        rk.inTangents.push_back(quatTangent());
        rk.outTangents.push_back(quatTangent());
    }
    for (float t : sampleTimes()) {
        const float c = std::clamp(t, kTimes.front(), kTimes.back());
        int k = 0;
        while (k + 2 < int(kTimes.size()) && c >= kTimes[k + 1]) ++k;
        const double td = double(kTimes[k + 1]) - kTimes[k], s = (c - kTimes[k]) / td;
        const double a = 2 * s * s * s - 3 * s * s + 1, b = td * (s * s * s - 2 * s * s + s);
        const double d = -2 * s * s * s + 3 * s * s, e = td * (s * s * s - s * s);
        const Eigen::Vector3d p = a * tk.values[k].cast<double>() + b * tk.outTangents[k].cast<double>() +
                                  d * tk.values[k + 1].cast<double>() + e * tk.inTangents[k + 1].cast<double>();
        EXPECT_LT((evaluateChannel(tk, t).cast<double>() - p).cwiseAbs().maxCoeff(), 1e-5) << t;
        const Eigen::Vector4d q = a * rk.values[k].coeffs().cast<double>() + b * rk.outTangents[k].coeffs().cast<double>() +
                                  d * rk.values[k + 1].coeffs().cast<double>() + e * rk.inTangents[k + 1].coeffs().cast<double>();
        Quat expected;
        expected.coeffs() = q.normalized().cast<float>();
        EXPECT_LT((evaluateChannel(rk, t).coeffs() - expected.coeffs()).cwiseAbs().maxCoeff(), 1e-5f) << t;
    }
}

TEST(Interpolation, EachSegmentUsesItsOwnKeysInterpolation) {
    auto tk = translations(Interpolation::Spline);
    tk.interpolation[1] = Interpolation::Step;
    tk.interpolation[2] = Interpolation::Linear;
    EXPECT_EQ(evaluateChannel(tk, 1.0f), tk.values[1]);  // 0.3 .. 1.25 holds key 1
    const Vec3 mid = 0.5f * (tk.values[2] + tk.values[3]);
    EXPECT_LT((evaluateChannel(tk, 0.5f * (kTimes[2] + kTimes[3])) - mid).norm(), 1e-5f);
    // Without an interpolation list the channel is a spline.
    auto bare = translations(Interpolation::Spline);
    bare.interpolation.clear();
    EXPECT_EQ(evaluateChannel(bare, 2.0f), evaluateChannel(translations(Interpolation::Spline), 2.0f));
}

TEST(Interpolation, OneKeyHoldsEverywhere) {
    const auto k = keyframes<Vec3>({0.5f}, {Vec3(1, 2, 3)}, Interpolation::Spline);
    for (float t : {-1.0f, 0.5f, 7.0f}) EXPECT_EQ(evaluateChannel(k, t), Vec3(1, 2, 3));
}

TEST(ClipTime, LoopsOrClamps) {
    EXPECT_FLOAT_EQ(clipTime(2.5f, 2.0f, true), 0.5f);
    EXPECT_FLOAT_EQ(clipTime(-0.5f, 2.0f, true), 1.5f);
    EXPECT_FLOAT_EQ(clipTime(4.0f, 2.0f, true), 0.0f);
    EXPECT_FLOAT_EQ(clipTime(1.0f, 0.0f, true), 0.0f);
    EXPECT_FLOAT_EQ(clipTime(2.5f, 2.0f, false), 2.5f);  // the tracks hold their last keys
    EXPECT_GE(clipTime(-1e-9f, 2.0f, true), 0.0f);
    EXPECT_LT(clipTime(-1e-9f, 2.0f, true), 2.0f);
}
