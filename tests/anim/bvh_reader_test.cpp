// BVH: joint positions after forward kinematics agree with frames worked out by hand (channel
// orders per joint, position channels replacing the OFFSET, End Sites as joints), frame k at
// k * Frame Time, CRLF, and file:line errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/anim/clip_evaluation.hpp"
#include "core/io/asset_spec.hpp"
#include "core/io/bvh/bvh_reader.hpp"
#include "core/pose/forward_kinematics.hpp"
#include "test_support.hpp"

using namespace marionette;

namespace {

// Hips (positions + Z X Y rotations), Chest (Z X Y) with an End Site, Leg (X Y Z) with an End
// Site written on one line.
const char* kBvh =
    "HIERARCHY\n"
    "ROOT Hips\n"
    "{\n"
    "  OFFSET 1 2 3\n"
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "  JOINT Chest\n"
    "  {\n"
    "    OFFSET 0 5 0\n"
    "    CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "    End Site\n"
    "    {\n"
    "      OFFSET 0 4 0\n"
    "    }\n"
    "  }\n"
    "  JOINT Leg\n"
    "  {\n"
    "    OFFSET 2 0 0\n"
    "    CHANNELS 3 Xrotation Yrotation Zrotation\n"
    "    End Site { OFFSET 0 -3 0 }\n"
    "  }\n"
    "}\n"
    "MOTION\n"
    "Frames: 3\n"
    "Frame Time: 0.5\n"
    "0 0 0 0 0 0 0 0 0 0 0 0\n"
    "10 20 30 90 0 0 0 0 90 0 90 0\n"
    "0 0 0 0 0 0 90 90 0 0 0 0\n";

std::vector<Vec3> jointPositions(const BvhMotion& m, float time) {
    AffineList world;
    forwardKinematics(m.skeleton, evaluateClip(m.clip, m.skeleton, time), world);
    std::vector<Vec3> p;
    for (const Affine& a : world) p.push_back(a.translation());
    return p;
}

void expectPositions(const std::vector<Vec3>& got, const std::vector<Vec3>& want, const char* what) {
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t j = 0; j < got.size(); ++j)
        EXPECT_LT((got[j] - want[j]).norm(), 1e-5f) << what << " joint " << j << ": " << got[j].transpose() << " vs " << want[j].transpose();
}

}  // namespace

TEST(BvhReader, HierarchyInFileOrderWithEndSites) {
    const BvhMotion m = parseBvh(kBvh, "walk.bvh");
    ASSERT_EQ(m.skeleton.size(), 5);
    const char* names[] = {"Hips", "Chest", "Chest_end", "Leg", "Leg_end"};
    const int parents[] = {-1, 0, 1, 0, 3};
    for (int j = 0; j < 5; ++j) {
        EXPECT_EQ(m.skeleton.joint(j).name, names[j]);
        EXPECT_EQ(m.skeleton.joint(j).parent, parents[j]);
    }
    EXPECT_EQ(m.frames, 3);
    EXPECT_FLOAT_EQ(m.frameTime, 0.5f);
    EXPECT_FLOAT_EQ(m.clip.duration, 1.0f);
    EXPECT_EQ(m.clip.name, "walk");
    ASSERT_EQ(m.clip.tracks.size(), 3u);  // the End Sites have no channels
    // The rest pose: OFFSETs, but the hips where frame 0 has them (its positions are 0 0 0).
    EXPECT_EQ(m.skeleton.joint(0).rest.translation, Vec3(0, 0, 0));
    EXPECT_EQ(m.skeleton.joint(1).rest.translation, Vec3(0, 5, 0));
}

TEST(BvhReader, JointPositionsAgreeWithFramesWorkedByHand) {
    const BvhMotion m = parseBvh(kBvh, "walk.bvh");
    // Frame 0, all zero: the root's position channels replace its OFFSET (1 2 3).
    expectPositions(jointPositions(m, 0.0f), {{0, 0, 0}, {0, 5, 0}, {0, 9, 0}, {2, 0, 0}, {2, -3, 0}}, "frame 0");
    // Frame 1 at t = 0.5: hips at (10,20,30) turned Rz(90) (x -> y, y -> -x); the chest's
    // Ry(90) leaves its +y bone alone; the leg's Ry(90) turns its -y bone about y too.
    //   chest = (10,20,30) + Rz90 (0,5,0) = (5,20,30);  chest_end = chest + Rz90 Ry90 (0,4,0) = (1,20,30)
    //   leg = (10,20,30) + Rz90 (2,0,0) = (10,22,30);   leg_end = leg + Rz90 Ry90 (0,-3,0) = (13,22,30)
    expectPositions(jointPositions(m, 0.5f), {{10, 20, 30}, {5, 20, 30}, {1, 20, 30}, {10, 22, 30}, {13, 22, 30}}, "frame 1");
    // Frame 2 at t = 1: the chest's Zrotation 90 then Xrotation 90, in that order:
    // Rz90 Rx90 (0,4,0) = Rz90 (0,0,4) = (0,0,4). (Rx90 Rz90 would give (-4,0,0).)
    expectPositions(jointPositions(m, 1.0f), {{0, 0, 0}, {0, 5, 0}, {0, 5, 4}, {2, 0, 0}, {2, -3, 0}}, "frame 2");
    // Between frames 0 and 1, linearly: the hips halfway.
    EXPECT_LT((jointPositions(m, 0.25f)[0] - Vec3(5, 10, 15)).norm(), 1e-5f);
}

TEST(BvhReader, CrlfAndTabsReadTheSame) {
    std::string crlf;
    for (char c : std::string(kBvh)) {
        if (c == '\n') crlf += "\r\n";
        else crlf += c == ' ' ? '\t' : c;
    }
    const BvhMotion a = parseBvh(kBvh, "a.bvh"), b = parseBvh(crlf, "b.bvh");
    for (float t : {0.0f, 0.3f, 0.5f, 1.0f}) expectPositions(jointPositions(b, t), jointPositions(a, t), "crlf");
}

TEST(BvhReader, PositionChannelsOnAnyJointReplaceThatAxis) {
    const BvhMotion m = parseBvh("HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 1 Yrotation\n"
                                 "JOINT B\n{\nOFFSET 1 2 3\nCHANNELS 2 Yposition Zrotation\nEnd Site\n{\nOFFSET 1 0 0\n}\n}\n}\n"
                                 "MOTION\nFrames: 1\nFrame Time: 0.1\n0 7 90\n",
                                 "p.bvh");
    expectPositions(jointPositions(m, 0), {{0, 0, 0}, {1, 7, 3}, {1, 8, 3}}, "positions on B");
}

TEST(BvhReader, ErrorsNameFileAndLine) {
    const auto parse = [](std::string text) { return [text] { parseBvh(text, "bad.bvh"); }; };
    const std::string head = "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n}\nMOTION\n";
    expectInputError(parse(head + "Frames: 1\nFrame Time: 0.1\n1 2\n"), 10, "frame 0 has 2 numbers, but the hierarchy has 3 channels");
    expectInputError(parse(head + "Frames: 1\nFrame Time: 0.1\n1 2 3\n4 5 6\n"), 11, "more frame lines than 'Frames: 1'");
    expectInputError(parse(head + "Frames: 3\nFrame Time: 0.1\n1 2 3\n"), 0, "'Frames: 3' but the file has 1 frame lines");
    expectInputError(parse(head + "Frames: 1\nFrame Time: 0\n1 2 3\n"), 9, "Frame Time must be positive");
    expectInputError(parse(head + "Frames: x\n"), 8, "Frames 'x'");
    expectInputError(parse(head + "Frame: 1\n"), 8, "expected 'Frames: ...'");
    expectInputError(parse(head + "Frames: 1\nFrame Time: 0.1\n1 2 q\n"), 10, "channel value 'q' is not a number");
    expectInputError(parse("HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 1 Wrotation\n}\n"), 5, "'Wrotation' is not a channel");
    expectInputError(parse("HIERARCHY\nROOT A\n{\nCHANNELS 7\n"), 4, "a joint has 0 to 6 channels");
    expectInputError(parse("HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\n}\n"), 0, "the file ends where MOTION should be");
    expectInputError(parse("HIERARCHY\nROOT A\n{\nJOINT B\n{\n}\nOFFSET 0 0 0\n}\nMOTION\n"), 4, "joint 'B' has no OFFSET");
    expectInputError(parse("HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nEnd Site\n{\nOFFSET 0 1 0\nCHANNELS 1 Xrotation\n"), 8, "an End Site has no channels");
    expectInputError(parse("HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\n}\nROOT B\n"), 6, "a second ROOT");
    expectInputError(parse("HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nfoo\n"), 5, "unexpected 'foo' in the hierarchy");
    expectInputError(parse("ROOT A\n"), 1, "expected HIERARCHY");
    expectInputError(parse(""), 0, "empty file");
}

TEST(BvhReader, LoadsThroughTheRegistryAsASkeletonAndItsClip) {
    const auto dir = std::filesystem::temp_directory_path() / ("bvh_asset_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "walk.bvh").string();
    std::ofstream(path) << kBvh;
    const Asset asset = loadAsset(AssetSpec::fromArgument(path));
    EXPECT_EQ(asset.format, "bvh");
    ASSERT_EQ(asset.characters.size(), 1u);
    EXPECT_FALSE(asset.characters[0]->hasMesh());
    EXPECT_EQ(asset.characters[0]->skeleton.size(), 5);
    ASSERT_EQ(asset.clips.size(), 1u);
    EXPECT_EQ(asset.clips[0]->tracks.size(), 3u);
    std::filesystem::remove_all(dir);
}
