#include "core/io/gltf/gltf_rotation_resampling.hpp"

#include <cmath>
#include <limits>

#include "core/anim/rotation_chart.hpp"
#include "core/anim/track_segment.hpp"

namespace marionette::gltf {

namespace {

// Each final interval is checked at this many interior points, and held to half the bound:
// slerp's error against a smooth curve is close to a parabola over an interval, so points
// this dense cannot miss its peak by anything near a factor of two.
constexpr int kChecks = 8;
constexpr double kTargetFraction = 0.5;
constexpr int kMaxDepth = 40;

Quatd toDouble(const Quat& q) { return q.cast<double>().normalized(); }

// Shortest-path slerp, as the glTF reader (and any glTF viewer) plays a LINEAR segment.
Quatd slerp(const Quatd& a, const Quatd& b, double u) { return a * rotationExp(u * rotationLog(a.conjugate() * b)); }

class Resampler {
public:
    Resampler(ResampledRotation& out, double target) : out_(out), target_(target) {}

    void add(float time, Quat q) {
        q.normalize();
        if (!out_.values.empty() && out_.values.back().dot(q) < 0.0f) q.coeffs() = -q.coeffs();
        out_.times.push_back(time);
        out_.values.push_back(q);
    }

    // Samples strictly inside (a, b), in order, so that slerp from one to the next follows `segment`.
    void refine(const QuatSegment& segment, float a, float b, const Quat& qa, const Quat& qb, int depth) {
        const double error = intervalError(segment, a, b, qa, qb);
        const float middle = 0.5f * (a + b);
        if (error <= target_ || depth >= kMaxDepth || !(middle > a && middle < b)) {
            out_.maxMeasuredError = std::max(out_.maxMeasuredError, error);
            return;
        }
        out_.resampled = true;
        const Quat qm = segment.at(middle);
        refine(segment, a, middle, qa, qm, depth + 1);
        add(middle, qm);
        refine(segment, middle, b, qm, qb, depth + 1);
    }

private:
    static double intervalError(const QuatSegment& segment, float a, float b, const Quat& qa, const Quat& qb) {
        const Quatd da = toDouble(qa), db = toDouble(qb);
        double worst = 0;
        for (int k = 1; k <= kChecks; ++k) {
            const double u = double(k) / (kChecks + 1);
            const float t = static_cast<float>(a + u * (double(b) - double(a)));
            const Quat exact = segment.at(t);
            const double ut = (double(t) - a) / (double(b) - double(a));  // t as rounded to a float
            worst = std::max(worst, angleBetween(slerp(da, db, ut).cast<float>(), exact));
        }
        return worst;
    }

    ResampledRotation& out_;
    double target_;
};

}  // namespace

double angleBetween(const Quat& a, const Quat& b) {
    const Quatd d = toDouble(a).conjugate() * toDouble(b);
    return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

ResampledRotation resampleAsSlerp(const Keyframes<Quat>& keys, double bound) {
    ResampledRotation out;
    Resampler r(out, kTargetFraction * bound);
    const int n = keys.size();
    for (int i = 0; i < n; ++i) {
        r.add(keys.times[std::size_t(i)], keys.values[std::size_t(i)]);
        if (i + 1 == n) break;
        const float start = keys.times[std::size_t(i)], end = keys.times[std::size_t(i) + 1];
        switch (interpolationOf(keys, i)) {
        case Interpolation::Linear: break;
        case Interpolation::Step: {
            const float hold = std::nextafter(end, -std::numeric_limits<float>::infinity());
            if (hold > start) r.add(hold, keys.values[std::size_t(i)]);
            break;
        }
        case Interpolation::Spline:
        case Interpolation::Cubic: {
            const QuatSegment segment = makeSegment(keys, i);
            r.refine(segment, start, end, segment.at(start), segment.at(end), 0);
            break;
        }
        }
    }
    return out;
}

}  // namespace marionette::gltf
