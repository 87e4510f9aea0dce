#include "core/anim/retarget.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "core/anim/clip_check.hpp"
#include "core/anim/clip_evaluation.hpp"
#include "core/anim/rotation_chart.hpp"
#include "core/anim/track_segment.hpp"
#include "core/pose/forward_kinematics.hpp"

namespace marionette {

namespace {

using Mat3d = Eigen::Matrix3d;

// One skeleton's rest frames, rotation-only, as products of the local rest rotations (the
// same products the clip's rotations are composed with below).
struct RestFrames {
    std::vector<Quatd> rotation;  // world rotation of each joint at rest
    std::vector<Mat3d> linear;    // full linear part of the rest joint-to-world transform
    std::vector<int> depth;

    explicit RestFrames(const Skeleton& s) {
        const int n = s.size();
        rotation.resize(n);
        linear.resize(n);
        depth.assign(n, 0);
        for (int j : s.topologicalOrder()) {
            const int p = s.joint(j).parent;
            const Quatd local = s.joint(j).rest.rotation.cast<double>().normalized();
            rotation[j] = p < 0 ? local : rotation[p] * local;
            depth[j] = p < 0 ? 0 : depth[p] + 1;
            linear[j] = s.restWorld(j).linear().cast<double>();
        }
    }
    Quatd parentRotation(const Skeleton& s, int j) const {
        const int p = s.joint(j).parent;
        return p < 0 ? Quatd::Identity() : rotation[p];
    }
    Mat3d parentLinear(const Skeleton& s, int j) const {
        const int p = s.joint(j).parent;
        return p < 0 ? Mat3d::Identity() : linear[p];
    }
};

template <class T>
Interpolation commonInterpolation(const std::vector<const Keyframes<T>*>& channels) {
    bool allLinear = true, allStep = true;
    for (const auto* c : channels)
        for (int i = 0; i < c->size(); ++i) {
            const Interpolation how = interpolationOf(*c, i);
            allLinear = allLinear && how == Interpolation::Linear;
            allStep = allStep && how == Interpolation::Step;
        }
    return allStep ? Interpolation::Step : allLinear ? Interpolation::Linear : Interpolation::Spline;
}

std::vector<float> unionOfTimes(const std::vector<const std::vector<float>*>& lists) {
    std::set<float> all;
    for (const auto* l : lists) all.insert(l->begin(), l->end());
    return {all.begin(), all.end()};
}

class Retargeter {
public:
    Retargeter(const Clip& clip, const Skeleton& source, const Skeleton& target, const JointMap& map)
        : clip_(clip), source_(source), target_(target), map_(map), src_(source), dst_(target) {
        const int n = source.size();
        rotation_.assign(n, nullptr);
        translation_.assign(n, nullptr);
        scale_.assign(n, nullptr);
        for (const JointTrack& t : clip.tracks) {
            if (!t.rotation.empty()) rotation_[t.joint] = &t.rotation;
            if (!t.translation.empty()) translation_[t.joint] = &t.translation;
            if (!t.scale.empty()) scale_[t.joint] = &t.scale;
        }
    }

    Clip run(RetargetReport& report) {
        Clip out;
        out.name = clip_.name;
        out.duration = clip_.duration;
        report.drivenJoints = map_.mappedCount();
        if (report.drivenJoints == 0) throw std::invalid_argument("no target joint is driven by a source joint (no names match: give a map)");
        measureHeights(report);
        for (int j = 0; j < target_.size(); ++j) {
            if (map_.sourceOf[j] < 0) continue;
            JointTrack track;
            track.joint = j;
            rotationTrack(j, track.rotation, report);
            translationTrack(j, track.translation, report);
            scaleTrack(j, track.scale);
            if (!track.rotation.empty() || !track.translation.empty() || !track.scale.empty()) out.tracks.push_back(std::move(track));
        }
        return out;
    }

private:
    int mappedAncestor(int j) const {
        for (int p = target_.joint(j).parent; p >= 0; p = target_.joint(p).parent)
            if (map_.sourceOf[p] >= 0) return p;
        return -1;
    }

    void measureHeights(RetargetReport& report) {
        // The hips: the driven target joint nearest the root.
        int hips = -1;
        for (int j = 0; j < target_.size(); ++j)
            if (map_.sourceOf[j] >= 0 && (hips < 0 || dst_.depth[j] < dst_.depth[hips])) hips = j;
        report.hips = hips;
        const float ht = hipHeight(target_, hips), hs = hipHeight(source_, map_.sourceOf[hips]);
        const bool usable = ht > 1e-6f * target_.restExtent() && hs > 1e-6f * source_.restExtent();
        ratio_ = usable ? double(ht) / hs : double(target_.restExtent()) / source_.restExtent();
        report.heightRatio = static_cast<float>(ratio_);
    }

    Quatd sourceRotation(int k, float time) const {
        if (const auto* r = rotation_[k]) return evaluateChannel(*r, time).cast<double>().normalized();
        return source_.joint(k).rest.rotation.cast<double>().normalized();
    }
    bool animated(int k) const { return rotation_[k] && rotation_[k]->size() > 1; }

    // The source joints between sp (the source of j's nearest driven ancestor; -1: none) and
    // s: W_s(sp)^-1 W_s(s) = (product of `up`)^-1 * (product of `down`), each top-down.
    void path(int sp, int s, std::vector<int>& up, std::vector<int>& down) const {
        up.clear();
        down.clear();
        int a = sp, b = s;
        while (b >= 0 && (a < 0 || src_.depth[b] > src_.depth[a])) down.push_back(b), b = source_.joint(b).parent;
        while (a >= 0 && (b < 0 || src_.depth[a] > src_.depth[b])) up.push_back(a), a = source_.joint(a).parent;
        while (a != b) {
            up.push_back(a), a = source_.joint(a).parent;
            down.push_back(b), b = source_.joint(b).parent;
        }
        std::reverse(up.begin(), up.end());
        std::reverse(down.begin(), down.end());
    }

    Quatd product(const std::vector<int>& joints, std::size_t from, std::size_t to, float time) const {
        Quatd q = Quatd::Identity();
        for (std::size_t i = from; i < to; ++i) q = q * sourceRotation(joints[i], time);
        return q;
    }

    void rotationTrack(int j, Keyframes<Quat>& out, RetargetReport& report) {
        const int s = map_.sourceOf[j], pj = mappedAncestor(j), sp = pj < 0 ? -1 : map_.sourceOf[pj];
        const Quatd x = dst_.parentRotation(target_, j).conjugate() * (sp < 0 ? Quatd::Identity() : src_.rotation[sp]);
        const Quatd y = src_.rotation[s].conjugate() * dst_.rotation[j];
        std::vector<int> up, down;
        path(sp, s, up, down);
        std::vector<int> moving;
        for (int k : up) if (animated(k)) moving.push_back(k);
        for (int k : down) if (animated(k)) moving.push_back(k);
        const auto local = [&](float time) {
            return Quat((x * product(up, 0, up.size(), time).conjugate() * product(down, 0, down.size(), time) * y).normalized().cast<float>());
        };
        const Quat rest = target_.joint(j).rest.rotation;
        if (moving.empty()) {
            const Quat q = local(0);
            if (std::abs(std::abs(q.dot(rest)) - 1.0f) > 1e-7f) {
                out.times = {0};
                out.values = {q};
                out.interpolation = {Interpolation::Step};
            }
            return;
        }
        const auto at = std::find(down.begin(), down.end(), moving.front());
        if (moving.size() == 1 && at != down.end()) {
            // local(t) = A * L_k(t) * B: the source keys, mapped.
            const std::size_t i = static_cast<std::size_t>(at - down.begin());
            const Quatd a = x * product(up, 0, up.size(), 0).conjugate() * product(down, 0, i, 0);
            const Quatd b = product(down, i + 1, down.size(), 0) * y;
            const Keyframes<Quat>& src = *rotation_[moving.front()];
            out = src;
            for (auto& v : out.values) v = (a * v.cast<double>().normalized() * b).normalized().cast<float>();
            for (auto* tangents : {&out.inTangents, &out.outTangents})
                for (auto& v : *tangents) v = (a * v.cast<double>() * b).cast<float>();
            ++report.exactChannels;
            return;
        }
        std::vector<const std::vector<float>*> times;
        std::vector<const Keyframes<Quat>*> channels;
        for (int k : moving) times.push_back(&rotation_[k]->times), channels.push_back(rotation_[k]);
        out.times = unionOfTimes(times);
        const Interpolation how = commonInterpolation(channels);
        for (float t : out.times) out.values.push_back(local(t)), out.interpolation.push_back(how);
        ++report.resampledChannels;
    }

    void translationTrack(int j, Keyframes<Vec3>& out, RetargetReport& report) {
        const int s = map_.sourceOf[j];
        const Vec3d restT = target_.joint(j).rest.translation.cast<double>();
        const bool top = mappedAncestor(j) < 0;
        if (top && source_.joint(s).parent >= 0) {
            // The hips below an animated source root: follow s's world position, sampled.
            std::vector<const std::vector<float>*> times;
            std::vector<const Keyframes<Vec3>*> vec3;
            for (int k = s; k >= 0; k = source_.joint(k).parent) {
                if (translation_[k]) times.push_back(&translation_[k]->times), vec3.push_back(translation_[k]);
                if (rotation_[k] && k != s) times.push_back(&rotation_[k]->times);
                if (scale_[k] && k != s) times.push_back(&scale_[k]->times);
            }
            if (times.empty()) return;
            const Mat3d m = ratio_ * dst_.parentLinear(target_, j).inverse();
            const Vec3d restWorld = source_.restWorld(s).translation().cast<double>();
            Pose pose;
            AffineList world;
            out.times = unionOfTimes(times);
            const Interpolation how = vec3.empty() ? Interpolation::Linear : commonInterpolation(vec3);
            for (float t : out.times) {
                evaluateClip(clip_, source_, t, pose);
                forwardKinematics(source_, pose, world);
                const Vec3d p = world[s].translation().cast<double>();
                out.values.push_back((restT + m * (p - restWorld)).cast<float>());
                out.interpolation.push_back(how);
            }
            ++report.resampledChannels;
            return;
        }
        const Keyframes<Vec3>* src = translation_[s];
        if (!src) return;
        const Vec3d restS = source_.joint(s).rest.translation.cast<double>();
        if (!top) {
            // Another joint's own translation: carried only where it leaves its rest.
            const double eps = 1e-6 * source_.restExtent();
            bool moves = false;
            for (const Vec3& v : src->values) moves = moves || (v.cast<double>() - restS).norm() > eps;
            if (!moves) return;
        }
        const Mat3d m = ratio_ * dst_.parentLinear(target_, j).inverse() * src_.parentLinear(source_, s);
        out = *src;
        for (auto& v : out.values) v = (restT + m * (v.cast<double>() - restS)).cast<float>();
        for (auto* tangents : {&out.inTangents, &out.outTangents})
            for (auto& v : *tangents) v = (m * v.cast<double>()).cast<float>();
        ++report.exactChannels;
    }

    void scaleTrack(int j, Keyframes<Vec3>& out) const {
        const int s = map_.sourceOf[j];
        if (!scale_[s]) return;
        const Vec3d ratio = target_.joint(j).rest.scale.cast<double>().cwiseQuotient(
            source_.joint(s).rest.scale.cast<double>().cwiseMax(Vec3d::Constant(1e-12)));
        out = *scale_[s];
        for (auto& v : out.values) v = v.cast<double>().cwiseProduct(ratio).cast<float>();
        for (auto* tangents : {&out.inTangents, &out.outTangents})
            for (auto& v : *tangents) v = v.cast<double>().cwiseProduct(ratio).cast<float>();
    }

    const Clip& clip_;
    const Skeleton &source_, &target_;
    const JointMap& map_;
    RestFrames src_, dst_;
    std::vector<const Keyframes<Quat>*> rotation_;
    std::vector<const Keyframes<Vec3>*> translation_, scale_;
    double ratio_ = 1.0;
};

}  // namespace

float hipHeight(const Skeleton& skeleton, int hips) {
    float lowest = skeleton.restWorld(hips).translation().y();
    for (const Affine& a : skeleton.restWorlds()) lowest = std::min(lowest, a.translation().y());
    return skeleton.restWorld(hips).translation().y() - lowest;
}

Clip retargetClip(const Clip& clip, const Skeleton& source, const Skeleton& target, const JointMap& map,
                  RetargetReport* report) {
    if (const std::string problem = clipProblem(clip, source.size()); !problem.empty()) throw std::invalid_argument(problem);
    if (static_cast<int>(map.sourceOf.size()) != target.size())
        throw std::invalid_argument("the joint map has " + std::to_string(map.sourceOf.size()) + " entries for " +
                                    std::to_string(target.size()) + " target joints");
    for (int s : map.sourceOf)
        if (s >= source.size()) throw std::invalid_argument("the joint map names source joint " + std::to_string(s) + ", past the source's joints");
    RetargetReport local;
    Clip out = Retargeter(clip, source, target, map).run(report ? *report : local);
    return out;
}

bool sameJoints(const Skeleton& a, const Skeleton& b) {
    if (a.size() != b.size()) return false;
    for (int j = 0; j < a.size(); ++j)
        if (a.joint(j).name != b.joint(j).name || a.joint(j).parent != b.joint(j).parent) return false;
    return true;
}

ClipPtr clipOnto(const ClipPtr& clip, const Skeleton& source, const Skeleton& target, RetargetReport* report) {
    if (sameJoints(source, target)) return clip;
    return std::make_shared<Clip>(retargetClip(*clip, source, target, mapJointsByName(source, target), report));
}

}  // namespace marionette
