// Pose-space deformation: the .psd reader's errors, each example's target reproduced
// under every base method, nothing changed at rest, smooth blending in between, and the
// instance and file plumbing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/io/obj/obj_writer.hpp"
#include "core/io/pose_file.hpp"
#include "core/pose/forward_kinematics.hpp"
#include "core/psd/pose_space_deformer.hpp"
#include "core/psd/psd_file.hpp"
#include "core/scene/instance.hpp"
#include "core/skinning/tube_rig.hpp"
#include "test_support.hpp"

using namespace marionette;

namespace {

const char* const kMethods[] = {"lbs", "dqs", "cor", "mush"};

CharacterPtr arm() {
    TubeRigSpec spec;
    spec.rings = 30;
    spec.sides = 12;
    return makeTubeRig(spec);
}

Pose elbow(const Character& c, const Vec3& euler) {
    Pose pose = Pose::rest(c.skeleton);
    setJointEuler(c.skeleton, pose, 1, euler);
    return pose;
}

std::vector<Vec3> skinned(const Character& c, const SkinningMethod& m, const Pose& pose) {
    AffineList world, t;
    forwardKinematics(c.skeleton, pose, world);
    skinningTransforms(world, c.inverseBinds, t);
    std::vector<Vec3> out;
    skinCharacter(m, c, t, out);
    return out;
}

// A sculpt: the base method's result in `pose`, with a bump pushed out near the elbow.
std::vector<Vec3> sculpted(const Character& c, const Pose& pose, float amount) {
    std::vector<Vec3> target = skinned(c, method("lbs"), pose);
    for (std::size_t v = 0; v < target.size(); ++v) {
        const float x = c.mesh.positions[v].x();
        const Vec3 radial(0, c.mesh.positions[v].y(), c.mesh.positions[v].z());
        target[v] += amount * std::exp(-(x - 1.0f) * (x - 1.0f) / 0.05f) * radial;
    }
    return target;
}

double maxDistance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    double m = 0;
    for (std::size_t v = 0; v < a.size(); ++v) m = std::max(m, double((a[v] - b[v]).norm()));
    return m;
}

std::vector<PsdExample> examples(const Character& c) {
    std::vector<PsdExample> out;
    const Vec3 poses[] = {{0, 0, 1.2f}, {0, 0, -0.9f}, {1.3f, 0, 0}, {0, 0.8f, 0.6f}};
    for (int k = 0; k < 4; ++k) {
        const Pose p = elbow(c, poses[k]);
        out.push_back({p, sculpted(c, p, 0.4f + 0.1f * k), "test", k + 1});
    }
    return out;
}

}  // namespace

TEST(PsdFile, ReadsExamplesAndJointsWithPathsFromItsFolder) {
    const PsdFile f = parsePsd("# examples\npose a.pose mesh a.obj\n\npose /abs/b.pose mesh ../b.obj  # the bend\njoints lElbow 3\n",
                               "x.psd", "/data/rig");
    ASSERT_EQ(f.examples.size(), 2u);
    EXPECT_EQ(f.examples[0].pose, "/data/rig/a.pose");
    EXPECT_EQ(f.examples[0].mesh, "/data/rig/a.obj");
    EXPECT_EQ(f.examples[1].pose, "/abs/b.pose");
    EXPECT_EQ(f.examples[1].mesh, "/data/b.obj");
    EXPECT_EQ(f.examples[1].line, 4);
    EXPECT_EQ(f.joints, (std::vector<std::string>{"lElbow", "3"}));
    EXPECT_EQ(f.jointsLine, 5);
    const PsdFile back = parsePsd(formatPsd(f), "y.psd", "");
    EXPECT_EQ(back.examples[1].mesh, "/data/b.obj");
    EXPECT_EQ(back.joints, f.joints);
}

TEST(PsdFile, ErrorsNameTheLine) {
    expectInputError([] { parsePsd("pose a.pose\n", "x.psd", ""); }, 1, "pose FILE.pose mesh FILE.obj");
    expectInputError([] { parsePsd("pose a.pose obj a.obj\n", "x.psd", ""); }, 1, "pose FILE.pose mesh FILE.obj");
    expectInputError([] { parsePsd("pose a.pose mesh a.obj extra\n", "x.psd", ""); }, 1, "5 fields");
    expectInputError([] { parsePsd("pose a mesh b\nshape c\n", "x.psd", ""); }, 2, "unknown line 'shape'");
    expectInputError([] { parsePsd("pose a mesh b\njoints\n", "x.psd", ""); }, 2, "at least one joint");
    expectInputError([] { parsePsd("joints 1\npose a mesh b\njoints 2\n", "x.psd", ""); }, 3, "second 'joints'");
    expectInputError([] { parsePsd("# nothing\n", "x.psd", ""); }, 0, "no examples");
}

TEST(PoseSpaceDeformer, ReproducesEachExampleUnderEveryMethod) {
    const CharacterPtr c = arm();
    const PoseSpaceDeformer psd(c, examples(*c));
    const double diagonal = 2.0 * boundsOf(c->mesh.positions).radius();
    for (const char* id : kMethods) {
        const SkinningMethod& m = method(id);
        for (const PsdExample& e : psd.examples()) {
            std::vector<Vec3> rest, out(c->mesh.positions.size());
            psd.correctedRest(m, e.pose, rest);
            AffineList world, t;
            forwardKinematics(c->skeleton, e.pose, world);
            skinningTransforms(world, c->inverseBinds, t);
            m.skin({*c, t, rest}, {out, {}}, {});
            EXPECT_LE(maxDistance(out, e.target), 1e-4 * diagonal) << id << " example " << e.line;
            EXPECT_GT(maxDistance(skinned(*c, m, e.pose), e.target), 1e-2 * diagonal) << "the sculpt must matter";
        }
    }
}

// The packed path (what instances use): the same meshes as the Vec3 one under every
// method, at each example and between them, with the buffer kept from frame to frame,
// and refilled when another deformer or method used it last.
TEST(PoseSpaceDeformer, PackedCorrectionsMatchTheVec3Ones) {
    const CharacterPtr c = arm();
    const PoseSpaceDeformer psd(c, examples(*c));
    auto fewer = examples(*c);
    fewer.resize(2);
    for (PsdExample& e : fewer)
        for (Vec3& p : e.target) p += Vec3(0, 0.2f, 0);  // moves every vertex: fills every block
    const PoseSpaceDeformer other(c, fewer);
    ASSERT_NE(psd.serial(), other.serial());
    const double diagonal = 2.0 * boundsOf(c->mesh.positions).radius();
    std::vector<Pose> poses;
    for (const PsdExample& e : psd.examples()) poses.push_back(e.pose);
    poses.push_back(elbow(*c, Vec3(0.3f, 0.2f, 0.5f)));
    poses.push_back(Pose::rest(c->skeleton));
    PackedCorrectedRest packed;
    for (const char* id : kMethods) {
        const SkinningMethod& m = method(id);
        for (const PoseSpaceDeformer* d : {&other, &psd}) {  // `other` first: psd must refill what it left
            for (const Pose& pose : poses) {
                AffineList world, t;
                forwardKinematics(c->skeleton, pose, world);
                skinningTransforms(world, c->inverseBinds, t);
                std::vector<Vec3> rest, viaVec3(c->mesh.positions.size()), viaPacked(viaVec3.size());
                d->correctedRest(m, pose, rest);
                m.skin({*c, t, rest}, {viaVec3, {}}, {});
                d->correctedRestPacked(m, pose, packed);
                EXPECT_EQ(packed.filledFor, d->serial());
                m.skin({*c, t, {}, packed.positions}, {viaPacked, {}}, {});
                EXPECT_LE(maxDistance(viaPacked, viaVec3), 1e-6 * diagonal) << id;
                const std::size_t at = std::size_t(&pose - poses.data());
                if (at < d->examples().size()) {  // an example's pose: its sculpt shows
                    EXPECT_GT(maxDistance(viaPacked, skinned(*c, m, pose)), 1e-3 * diagonal) << id << " example " << at;
                }
            }
        }
    }
    // The sparse blocks: a local sculpt leaves blocks without entries, and those keep the rest.
    const auto& corr = psd.corrections(method("lbs"));
    const std::size_t blocks = (c->mesh.positions.size() + 15) / 16;
    EXPECT_LT(corr.blocks.size(), blocks);
    EXPECT_GT(corr.blocks.size(), 0u);
}

TEST(PoseSpaceDeformer, ChangesNothingAtRest) {
    const CharacterPtr c = arm();
    const PoseSpaceDeformer psd(c, examples(*c));
    for (const char* id : kMethods) {
        std::vector<Vec3> rest;
        psd.correctedRest(method(id), Pose::rest(c->skeleton), rest);
        EXPECT_LE(maxDistance(rest, c->mesh.positions), 1e-6) << id;
    }
    std::vector<double> w;
    psd.exampleWeights(Pose::rest(c->skeleton), w);
    for (double x : w) EXPECT_NEAR(x, 0.0, 1e-9);
}

TEST(PoseSpaceDeformer, BlendsSmoothlyBetweenExamples) {
    // Along a path from rest to the first example the correction grows without jumps: no
    // step is far larger than the mean step.
    const CharacterPtr c = arm();
    const PoseSpaceDeformer psd(c, examples(*c));
    std::vector<Vec3> previous = c->mesh.positions, rest;
    std::vector<double> steps;
    for (int i = 1; i <= 40; ++i) {
        psd.correctedRest(method("lbs"), elbow(*c, Vec3(0, 0, 1.2f * i / 40)), rest);
        steps.push_back(maxDistance(rest, previous));
        previous = rest;
    }
    double mean = 0, largest = 0;
    for (double s : steps) mean += s / steps.size(), largest = std::max(largest, s);
    EXPECT_GT(mean, 0.0);
    EXPECT_LT(largest, 4 * mean);
    std::vector<double> w;
    psd.exampleWeights(elbow(*c, Vec3(0, 0, 0.6f)), w);
    EXPECT_GT(w[0], 0.1);
    EXPECT_LT(w[0], 0.9);
}

TEST(PoseSpaceDeformer, PicksTheJointsThatDiffer) {
    const CharacterPtr c = arm();
    const PoseSpaceDeformer psd(c, examples(*c));
    EXPECT_EQ(psd.joints(), std::vector<int>{1});
    const PoseSpaceDeformer given(c, examples(*c), {1, 2});
    EXPECT_EQ(given.joints(), (std::vector<int>{1, 2}));
}

TEST(PoseSpaceDeformer, RejectsBadExamples) {
    const CharacterPtr c = arm();
    auto twice = examples(*c);
    twice[2].pose = twice[0].pose;
    expectInputError([&] { PoseSpaceDeformer(c, twice); }, 3, "same pose");
    auto atRest = examples(*c);
    atRest[1].pose = Pose::rest(c->skeleton);
    expectInputError([&] { PoseSpaceDeformer(c, atRest); }, 2, "rest pose");
    auto small = examples(*c);
    small[3].target.pop_back();
    expectInputError([&] { PoseSpaceDeformer(c, small); }, 4, "vertices");
}

TEST(PoseSpaceDeformer, InstancesApplyItOnTopOfTheirMethod) {
    const CharacterPtr c = arm();
    auto psd = std::make_shared<const PoseSpaceDeformer>(c, examples(*c));
    Instance instance(c);
    instance.setPose(psd->examples()[1].pose);
    const std::uint64_t before = instance.poseRevision();
    const std::vector<Vec3> plain = instance.positions();
    instance.setCorrectives(psd);
    EXPECT_NE(instance.poseRevision(), before);
    const double diagonal = 2.0 * boundsOf(c->mesh.positions).radius();
    EXPECT_LE(maxDistance(instance.positions(), psd->examples()[1].target), 1e-4 * diagonal);
    instance.method = &method("cor");
    EXPECT_LE(maxDistance(instance.positions(), psd->examples()[1].target), 1e-4 * diagonal);
    instance.setCorrectives(nullptr);
    instance.method = &method("lbs");
    EXPECT_LE(maxDistance(instance.positions(), plain), 1e-7);
}

TEST(PoseSpaceDeformer, LoadsAPsdFile) {
    const CharacterPtr c = arm();
    const auto dir = std::filesystem::temp_directory_path() / ("psd_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir / "examples");
    const auto ex = examples(*c);
    std::string text = "# two sculpts\n";
    for (int k = 0; k < 2; ++k) {
        const std::string name = "examples/e" + std::to_string(k);
        writePose((dir / (name + ".pose")).string(), ex[k].pose, c->skeleton);
        writeObj((dir / (name + ".obj")).string(), ex[k].target, c->mesh.triangles, "sculpt");
        text += "pose " + name + ".pose mesh " + name + ".obj\n";
    }
    std::ofstream((dir / "arm.psd").string()) << text << "joints joint1\n";
    const PoseSpaceDeformerPtr psd = loadPoseSpaceDeformer((dir / "arm.psd").string(), c);
    ASSERT_EQ(psd->examples().size(), 2u);
    EXPECT_EQ(psd->joints(), std::vector<int>{1});
    EXPECT_LE(maxDistance(psd->examples()[1].target, ex[1].target), 1e-6);

    std::ofstream((dir / "bad.psd").string()) << text << "joints elbow\n";
    expectInputError([&] { loadPoseSpaceDeformer((dir / "bad.psd").string(), c); }, 4, "no joint 'elbow'");
    writeObj((dir / "small.obj").string(), std::vector<Vec3>(5, Vec3::Zero()), {}, "too small");
    std::ofstream((dir / "small.psd").string()) << "pose examples/e0.pose mesh small.obj\n";
    expectInputError([&] { loadPoseSpaceDeformer((dir / "small.psd").string(), c); }, 1, "has 5 vertices");
    std::filesystem::remove_all(dir);
}

// 16-bit corrections: a local sculpt's blocks are stored mostly in 16 bits, a block whose range is
// too large for them (a sculpt that moves the whole arm by a fifth of its length) in
// floats, and either way every example is reproduced within 2e-6 of the diagonal, 50 times
// inside the 1e-4 of the test above: the quantization adds at most the deformer's rounding
// threshold, 1e-6 of the diagonal, per vertex in rest space (16 bits for the far sculpt's
// blocks would add up to 5e-6).
TEST(PoseSpaceDeformer, SixteenBitCorrectionsStayWithinRounding) {
    const CharacterPtr c = arm();
    const double diagonal = 2.0 * boundsOf(c->mesh.positions).radius();
    auto moved = examples(*c);
    for (PsdExample& e : moved)
        for (Vec3& p : e.target) p += Vec3(0, 0.2f * float(diagonal), 0);
    const PoseSpaceDeformer local(c, examples(*c)), far(c, moved);
    const auto& l = local.corrections(method("lbs"));
    const auto& f = far.corrections(method("lbs"));
    EXPECT_GT(l.quantizedExample.size(), 4 * l.floatExample.size());
    EXPECT_GT(f.floatExample.size(), 0u);
    EXPECT_NEAR(l.rounding, 1e-6 * diagonal, 1e-3 * l.rounding);
    for (const PoseSpaceDeformer* d : {&local, &far})
        for (const char* id : kMethods) {
            const SkinningMethod& m = method(id);
            for (const PsdExample& e : d->examples()) {
                AffineList world, t;
                forwardKinematics(c->skeleton, e.pose, world);
                skinningTransforms(world, c->inverseBinds, t);
                PackedCorrectedRest packed;
                d->correctedRestPacked(m, e.pose, packed);
                std::vector<Vec3> out(c->mesh.positions.size());
                m.skin({*c, t, {}, packed.positions}, {out, {}}, {});
                EXPECT_LE(maxDistance(out, e.target), 2e-6 * diagonal) << id << " example " << e.line;
            }
        }
}

// A corrected rest mesh of 4 MiB or more is written with streaming stores (AVX-512 CPUs),
// a smaller one with ordinary ones: the big path gives what the Vec3 path gives too.
TEST(PoseSpaceDeformer, BigMeshesGetTheSameCorrectionsThroughStreamingStores) {
    TubeRigSpec spec;
    spec.rings = 700;
    spec.sides = 512;  // 358,400 vertices: 4.3 MB of packed rest positions
    const CharacterPtr c = makeTubeRig(spec);
    ASSERT_GE(c->mesh.positions.size() * sizeof(Vec3), std::size_t{4} << 20);
    std::vector<PsdExample> two = examples(*c);
    two.resize(2);
    const PoseSpaceDeformer psd(c, two);
    const SkinningMethod& lbs = method("lbs");
    const double diagonal = 2.0 * boundsOf(c->mesh.positions).radius();
    PackedCorrectedRest packed;
    for (const Pose& pose : {elbow(*c, Vec3(0.3f, 0.2f, 0.5f)), two[0].pose}) {  // the example's last: checked below
        AffineList world, t;
        forwardKinematics(c->skeleton, pose, world);
        skinningTransforms(world, c->inverseBinds, t);
        std::vector<Vec3> rest, viaVec3(c->mesh.positions.size()), viaPacked(viaVec3.size());
        psd.correctedRest(lbs, pose, rest);
        lbs.skin({*c, t, rest}, {viaVec3, {}}, {});
        psd.correctedRestPacked(lbs, pose, packed);
        lbs.skin({*c, t, {}, packed.positions}, {viaPacked, {}}, {});
        EXPECT_LE(maxDistance(viaPacked, viaVec3), 1e-6 * diagonal);
    }
    std::vector<Vec3> out(c->mesh.positions.size());  // packed holds the example pose's corrections
    AffineList world, t;
    forwardKinematics(c->skeleton, two[0].pose, world);
    skinningTransforms(world, c->inverseBinds, t);
    lbs.skin({*c, t, {}, packed.positions}, {out, {}}, {});
    EXPECT_GT(maxDistance(out, skinned(*c, lbs, two[0].pose)), 1e-3 * diagonal) << "the sculpt must show";
}

// Each block and example in the fewest bytes that stay within rounding: on a tube whose
// blocks each hold part of one ring (vertices with the same weights), a sculpt that moves
// the surface by a small constant is stored as uniform entries, a small radial swelling
// (rows that vary a little across a block) as 8-bit ones and a larger one as 16-bit ones.
// One deformer holds the three, so its blocks mix the kinds; each example is reproduced
// within 2e-6 of the diagonal (the storage adds at most the rounding threshold per vertex
// in rest space), which a kind added with the wrong scale, offset or row fails. Run on a
// mesh under 4 MiB (ordinary stores) and on one over (AVX-512 streaming stores).
TEST(PoseSpaceDeformer, BlockEntriesTakeTheFewestBytesThatStayWithinRounding) {
    for (const int sides : {64, 512}) {
        TubeRigSpec spec;
        spec.sides = sides;
        spec.rings = sides == 64 ? 20 : 700;  // 700 x 512: 4.3 MB of packed rest positions
        const CharacterPtr c = makeTubeRig(spec);
        const float diagonal = 2.0f * boundsOf(c->mesh.positions).radius();
        const Vec3 poses[] = {{0, 0, 1.2f}, {0, 0, -0.9f}, {1.3f, 0, 0}};
        std::vector<PsdExample> sculpts;
        for (int k = 0; k < 3; ++k) {
            const Pose p = elbow(*c, poses[k]);
            std::vector<Vec3> target = skinned(*c, method("lbs"), p);
            for (std::size_t v = 0; v < target.size(); ++v) {
                const Vec3 radial(0, c->mesh.positions[v].y() / spec.radius, c->mesh.positions[v].z() / spec.radius);
                target[v] += k == 0 ? Vec3(1e-3f * diagonal * Vec3(1.0f, 0.5f, 0.25f))
                                    : Vec3((k == 1 ? 1e-4f : 1e-2f) * diagonal * radial);
            }
            sculpts.push_back({p, target, "test", k + 1});
        }
        const PoseSpaceDeformer psd(c, sculpts);
        const auto& corr = psd.corrections(method("lbs"));
        auto share = [](const std::vector<std::uint32_t>& kindExample, std::uint32_t example, std::size_t of) {
            return double(std::count(kindExample.begin(), kindExample.end(), example)) / double(of);
        };
        const std::size_t blocks = corr.blocks.size();
        EXPECT_GT(share(corr.uniformExample, 0, blocks), 0.9) << sides;
        EXPECT_GT(share(corr.byteExample, 1, blocks), 0.9) << sides;
        EXPECT_GT(share(corr.quantizedExample, 2, blocks), 0.9) << sides;
        for (const char* id : kMethods) {
            if (sides == 512 && std::string(id) != "lbs") continue;  // the big mesh: the streaming pass once
            const SkinningMethod& m = method(id);
            for (const PsdExample& e : psd.examples()) {
                AffineList world, t;
                forwardKinematics(c->skeleton, e.pose, world);
                skinningTransforms(world, c->inverseBinds, t);
                PackedCorrectedRest packed;
                psd.correctedRestPacked(m, e.pose, packed);
                std::vector<Vec3> out(c->mesh.positions.size()), rest;
                m.skin({*c, t, {}, packed.positions}, {out, {}}, {});
                EXPECT_LE(maxDistance(out, e.target), 2e-6 * diagonal) << sides << " " << id << " example " << e.line;
                psd.correctedRest(m, e.pose, rest);
                m.skin({*c, t, rest}, {out, {}}, {});
                EXPECT_LE(maxDistance(out, e.target), 2e-6 * diagonal) << sides << " " << id << " example " << e.line;
            }
        }
    }
}
