#include "core/psd/pose_space_deformer.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <atomic>
#include <cmath>

#include "core/error.hpp"
#include "core/io/obj/obj_reader.hpp"
#include "core/io/pose_file.hpp"
#include "core/pose/forward_kinematics.hpp"
#include "core/psd/psd_file.hpp"
#include "core/skinning/packed_skin.hpp"

namespace marionette {

namespace {

// Two centers closer than this (radians, over all pose-space joints) are the same pose.
constexpr double kSamePose = 1e-4;

// A joint's rotation relative to its rest as a rotation vector (axis times angle, the
// angle in [0, pi]).
Eigen::Vector3d rotationVector(const Quat& rest, const Quat& posed) {
    Eigen::Quaterniond q = (rest.cast<double>().conjugate() * posed.cast<double>()).normalized();
    if (q.w() < 0) q.coeffs() = -q.coeffs();
    const double s = q.vec().norm();
    if (s < 1e-12) return 2.0 * q.vec();  // small angles: 2 sin(a/2) axis ~ a axis
    return (2.0 * std::atan2(s, q.w()) / s) * q.vec();
}

double gaussian(double distance, double width) { return std::exp(-(distance * distance) / (width * width)); }

[[noreturn]] void failAt(const PsdExample& e, const std::string& what) { throw InputError(e.source, e.line, what); }

std::string where(const PsdExample& e) { return e.line > 0 ? "line " + std::to_string(e.line) : e.source; }

// PackedSkin's layout: blocks of 16 vertices, a row of x's, one of y's, one of z's.
constexpr std::size_t kPackedLanes = PackedSkin::kBlockVertices;
constexpr std::size_t kPackedBlockFloats = 3 * kPackedLanes;

// sum += w * delta over a block's 48 floats: contiguous, so the compiler vectorizes it.
void accumulate(float* __restrict sum, float w, const float* __restrict delta) {
    for (std::size_t c = 0; c < kPackedBlockFloats; ++c) sum[c] += w * delta[c];
}

// out block = rest block + sum of its entries' weighted deltas, for each corrected block.
// Compiled for AVX-512, AVX2 and the baseline, picked once per call by the CPU (a block's
// 48 floats are 3 AVX-512 registers: a frame is a few FMAs per corrected vertex).
__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"))) void addBlockCorrections(
    std::size_t count, const std::uint32_t* blocks, const std::uint32_t* entries, const std::uint32_t* example,
    const float* deltas, const float* weights, const float* rest, float* out) {
    for (std::size_t i = 0; i < count; ++i) {
        const std::size_t o = std::size_t(blocks[i]) * kPackedBlockFloats;
        float sum[kPackedBlockFloats];
        for (std::size_t c = 0; c < kPackedBlockFloats; ++c) sum[c] = rest[o + c];
        for (std::uint32_t r = entries[i]; r < entries[i + 1]; ++r) {
            const float w = weights[example[r]];
            const float* d = deltas + kPackedBlockFloats * std::size_t(r);
            for (std::size_t c = 0; c < kPackedBlockFloats; ++c) sum[c] += w * d[c];
        }
        for (std::size_t c = 0; c < kPackedBlockFloats; ++c) out[o + c] = sum[c];
    }
}

std::atomic<std::uint64_t> nextSerial{1};

}  // namespace

PoseSpaceDeformer::PoseSpaceDeformer(CharacterPtr character, std::vector<PsdExample> examples, std::vector<int> joints)
    : character_(std::move(character)), examples_(std::move(examples)), joints_(std::move(joints)), serial_(nextSerial++) {
    const Character& c = *character_;
    const Skeleton& skeleton = c.skeleton;
    if (examples_.empty()) throw std::invalid_argument("pose-space deformation needs at least one example");
    for (const PsdExample& e : examples_) {
        if (e.pose.size() != skeleton.size())
            failAt(e, "the pose has " + std::to_string(e.pose.size()) + " joints, the character " +
                          std::to_string(skeleton.size()));
        if (e.target.size() != c.mesh.positions.size())
            failAt(e, "the target mesh has " + std::to_string(e.target.size()) + " vertices, the character " +
                          std::to_string(c.mesh.positions.size()));
    }
    const Pose rest = Pose::rest(skeleton);
    if (joints_.empty()) {
        // The joints whose rotation differs somewhere among the rest pose and the examples.
        for (int j = 0; j < skeleton.size(); ++j) {
            bool differs = false;
            for (const PsdExample& e : examples_)
                differs = differs || rotationVector(rest[j].rotation, e.pose[j].rotation).norm() > 1e-6;
            if (differs) joints_.push_back(j);
        }
    }
    centers_.push_back(features(rest));
    for (const PsdExample& e : examples_) centers_.push_back(features(e.pose));
    const std::size_t n = centers_.size();
    for (std::size_t a = 1; a < n; ++a) {
        if ((centers_[a] - centers_[0]).norm() < kSamePose)
            failAt(examples_[a - 1], "this example's pose is the rest pose (on the pose-space joints), which gets no correction");
        for (std::size_t b = 1; b < a; ++b)
            if ((centers_[a] - centers_[b]).norm() < kSamePose)
                failAt(examples_[a - 1], "this example has the same pose (on the pose-space joints) as the one on " +
                                             where(examples_[b - 1]));
    }
    // Width: the mean distance from each center to its nearest other.
    double sum = 0;
    for (std::size_t a = 0; a < n; ++a) {
        double nearest = INFINITY;
        for (std::size_t b = 0; b < n; ++b)
            if (a != b) nearest = std::min(nearest, (centers_[a] - centers_[b]).norm());
        sum += nearest;
    }
    width_ = sum / static_cast<double>(n);
    Eigen::MatrixXd phi(n, n);
    for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = 0; b < n; ++b) phi(a, b) = gaussian((centers_[a] - centers_[b]).norm(), width_);
    // The Gaussian kernel matrix of distinct centers is positive definite: invertible.
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(phi);
    if (!lu.isInvertible()) throw std::invalid_argument("pose-space deformation: the examples' poses are too close to tell apart");
    // The interpolant at x is sum_c lambda_c phi(|x - x_c|) with lambda solving phi * lambda
    // = values; so example k's weight at x is row k of phi^-1 applied to the kernel values.
    cardinal_ = lu.inverse().bottomRows(n - 1);
}

Eigen::VectorXd PoseSpaceDeformer::features(const Pose& pose) const {
    const Skeleton& skeleton = character_->skeleton;
    Eigen::VectorXd x(3 * joints_.size());
    for (std::size_t k = 0; k < joints_.size(); ++k)
        x.segment<3>(3 * k) = rotationVector(skeleton.joint(joints_[k]).rest.rotation, pose[joints_[k]].rotation);
    return x;
}

void PoseSpaceDeformer::exampleWeights(const Pose& pose, std::vector<double>& out) const {
    const Eigen::VectorXd x = features(pose);
    Eigen::VectorXd phi(centers_.size());
    for (std::size_t c = 0; c < centers_.size(); ++c) phi[c] = gaussian((x - centers_[c]).norm(), width_);
    const Eigen::VectorXd w = cardinal_ * phi;
    out.assign(w.data(), w.data() + w.size());
}

void PoseSpaceDeformer::correctedRest(const SkinningMethod& method, const Pose& pose, std::vector<Vec3>& out) const {
    const Corrections& corr = corrections(method);
    thread_local std::vector<double> weights;
    exampleWeights(pose, weights);
    out = character_->mesh.positions;
    const std::size_t n = out.size();
    const PackedSkin& packed = *packedSkin(*character_);  // the blocks are its slots
    for (std::size_t i = 0; i < corr.blocks.size(); ++i) {
        float sum[kPackedBlockFloats] = {};
        for (std::uint32_t r = corr.blockEntries[i]; r < corr.blockEntries[i + 1]; ++r)
            accumulate(sum, float(weights[corr.entryExample[r]]), corr.entryDeltas.data() + kPackedBlockFloats * std::size_t(r));
        const std::size_t s0 = std::size_t(corr.blocks[i]) * kPackedLanes;
        for (std::size_t l = 0; l < kPackedLanes && s0 + l < n; ++l)
            out[std::size_t(packed.vertexOfSlot(s0 + l))] += Vec3(sum[l], sum[kPackedLanes + l], sum[2 * kPackedLanes + l]);
    }
}

void PoseSpaceDeformer::correctedRestPacked(const SkinningMethod& method, const Pose& pose, PackedCorrectedRest& out) const {
    const Corrections& corr = corrections(method);
    const std::vector<float>& rest = packedSkin(*character_)->positions();
    if (out.filledFor != serial_ || out.method != &method || out.positions.size() != rest.size()) {
        out.positions = rest;  // once: the blocks no example moves stay the rest
        out.filledFor = serial_;
        out.method = &method;
    }
    thread_local std::vector<double> weights;
    thread_local std::vector<float> w;
    exampleWeights(pose, weights);
    w.assign(weights.begin(), weights.end());
    addBlockCorrections(corr.blocks.size(), corr.blocks.data(), corr.blockEntries.data(), corr.entryExample.data(),
                        corr.entryDeltas.data(), w.data(), rest.data(), out.positions.data());
}

const PoseSpaceDeformer::Corrections& PoseSpaceDeformer::corrections(const SkinningMethod& method) const {
    std::lock_guard lock(mutex_);
    auto& slot = corrections_[&method];
    if (slot) return *slot;

    const Character& c = *character_;
    const std::vector<Vec3>& rest = c.mesh.positions;
    const std::size_t n = rest.size(), k = examples_.size();
    const float h = std::max(boundsOf(rest).radius(), 1e-3f);  // the method is affine in rest: any step is exact
    const float keep = 1e-6f * 2.0f * h;                        // smaller corrections are rounding
    std::vector<Vec3> dense(n * k, Vec3::Zero());
    std::vector<std::uint8_t> singular(n, 0);
    std::vector<Vec3> base(n), shifted(n), moved(n);
    AffineList world, m;
    for (std::size_t e = 0; e < k; ++e) {
        forwardKinematics(c.skeleton, examples_[e].pose, world);
        skinningTransforms(world, c.inverseBinds, m);
        auto skin = [&](std::span<const Vec3> in, std::vector<Vec3>& out) { method.skin({c, m, in}, {out, {}}, {}); };
        skin(rest, base);
        std::vector<Mat3> jacobian(n);
        for (int axis = 0; axis < 3; ++axis) {
            for (std::size_t v = 0; v < n; ++v) moved[v] = rest[v] + h * Vec3::Unit(axis);
            skin(moved, shifted);
            for (std::size_t v = 0; v < n; ++v) jacobian[v].col(axis) = (shifted[v] - base[v]) / h;
        }
        // correction = J^-1 (target - base); least squares where J is singular.
        auto solve = [&](std::size_t v, const Vec3& r) -> Vec3 {
            const Eigen::Matrix3d j = jacobian[v].cast<double>();
            const double scale = std::max(j.norm(), 1e-30);
            if (std::abs(j.determinant()) > 1e-6 * scale * scale * scale) return (j.inverse() * r.cast<double>()).cast<float>();
            singular[v] = 1;
            return Eigen::JacobiSVD<Eigen::Matrix3d>(j, Eigen::ComputeFullU | Eigen::ComputeFullV)
                .solve(r.cast<double>())
                .cast<float>();
        };
        for (std::size_t v = 0; v < n; ++v) dense[v * k + e] = solve(v, examples_[e].target[v] - base[v]);
        // A second pass: skin rest + correction and correct what rounding left.
        for (std::size_t v = 0; v < n; ++v) moved[v] = rest[v] + dense[v * k + e];
        skin(moved, shifted);
        for (std::size_t v = 0; v < n; ++v) dense[v * k + e] += solve(v, examples_[e].target[v] - shifted[v]);
    }
    auto result = std::make_unique<Corrections>();
    for (std::size_t v = 0; v < n; ++v) {
        bool moves = false;
        for (std::size_t e = 0; e < k; ++e) moves = moves || dense[v * k + e].norm() > keep;
        if (moves) result->vertices.push_back(static_cast<std::uint32_t>(v));
    }
    // By blocks of the packed layout, each example only where it moves a vertex.
    const PackedSkin& packed = *packedSkin(*character_);  // its slots, which may not be mesh order
    for (std::size_t b = 0; b * kPackedLanes < n; ++b) {
        const std::size_t s0 = b * kPackedLanes, s1 = std::min(n, s0 + kPackedLanes);
        for (std::size_t e = 0; e < k; ++e) {
            bool moves = false;
            for (std::size_t s = s0; s < s1; ++s) moves = moves || dense[std::size_t(packed.vertexOfSlot(s)) * k + e].norm() > keep;
            if (!moves) continue;
            if (result->blocks.empty() || result->blocks.back() != b) {
                result->blocks.push_back(static_cast<std::uint32_t>(b));
                result->blockEntries.push_back(result->blockEntries.back());
            }
            ++result->blockEntries.back();
            result->entryExample.push_back(static_cast<std::uint32_t>(e));
            const std::size_t at = result->entryDeltas.size();
            result->entryDeltas.resize(at + kPackedBlockFloats, 0.0f);
            for (std::size_t s = s0; s < s1; ++s)
                for (int c = 0; c < 3; ++c)
                    result->entryDeltas[at + c * kPackedLanes + (s - s0)] = dense[std::size_t(packed.vertexOfSlot(s)) * k + e][c];
        }
    }
    result->unreachable = static_cast<int>(std::count(singular.begin(), singular.end(), 1));
    slot = std::move(result);
    return *slot;
}

PoseSpaceDeformerPtr loadPoseSpaceDeformer(const std::string& path, CharacterPtr character) {
    const PsdFile file = readPsd(path);
    std::vector<PsdExample> examples;
    for (const PsdFileExample& fe : file.examples) {
        PsdExample e;
        e.pose = readPose(fe.pose, character->skeleton);
        const Mesh target = readObj(fe.mesh);
        if (target.vertexCount() != character->mesh.vertexCount())
            throw InputError(path, fe.line, fe.mesh + " has " + std::to_string(target.vertexCount()) +
                                                " vertices, the character " + std::to_string(character->mesh.vertexCount()));
        e.target = target.positions;
        e.source = path;
        e.line = fe.line;
        examples.push_back(std::move(e));
    }
    std::vector<int> joints;
    for (const std::string& name : file.joints) {
        int j = character->skeleton.find(name);
        if (j < 0) {
            std::size_t used = 0;
            try {
                j = std::stoi(name, &used);
            } catch (const std::exception&) {
                used = 0;
            }
            if (used == 0 || used != name.size() || j < 0 || j >= character->skeleton.size())
                throw InputError(path, file.jointsLine, "no joint '" + name + "' (a name or an index 0.." +
                                                            std::to_string(character->skeleton.size() - 1) + ")");
        }
        if (std::find(joints.begin(), joints.end(), j) == joints.end()) joints.push_back(j);
    }
    return std::make_shared<const PoseSpaceDeformer>(std::move(character), std::move(examples), std::move(joints));
}

}  // namespace marionette
