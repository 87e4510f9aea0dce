// glTF export and the round trips of the interchange issue:
//   course -> glTF -> course: the same skinned vertices within 1e-6 of the bounding box
//   diagonal, in any pose; glTF -> glTF: the same; glTF -> course, where the rest rotations
//   could be baked: within 1e-5. And what the writer puts in the file.
// Every glTF written here is also kept for the validator test (MARIONETTE_GLTF_EXPORTS).
#include <gtest/gtest.h>

#include <fstream>

#include "core/builtin/builtin_characters.hpp"
#include "core/io/course/course_writer.hpp"
#include "core/io/gltf/gltf_builder.hpp"
#include "core/io/gltf/gltf_writer.hpp"
#include "core/io/rest_binding.hpp"
#include "io_test_support.hpp"
#include "test_support.hpp"
#include "test_gltf.hpp"

using namespace marionette;
using iotest::relativeError;

namespace {

// Writes the asset as glTF (kept for the validator too) and reads it back.
Asset throughGltf(const Asset& asset, const std::string& name, GltfWriteOptions options = {}) {
    iotest::ScratchDir dir;
    options.binary = name.size() > 4 && name.substr(name.size() - 4) == ".glb";
    const std::string path = dir / name;
    writeGltf(asset, path, options);
    const std::string keep = iotest::exportPath(name);
    if (!keep.empty()) std::filesystem::copy_file(path, keep, std::filesystem::copy_options::overwrite_existing);
    return loadAsset(AssetSpec::fromArgument(path));
}

Asset assetOf(CharacterPtr c) {
    Asset a;
    a.source = c->name;
    a.characters.push_back(std::move(c));
    return a;
}

CharacterPtr throughCourse(const CharacterPtr& c, std::vector<std::string>& notes) {
    iotest::ScratchDir dir;
    writeCourseFiles(*c, dir / "out", notes);
    return loadCharacter(AssetSpec::fromArgument(dir / "out"));
}

// A pose of the original rig in the baked, translation-only rig: each joint's rotation
// about its old axes, about world-aligned ones (course_writer.hpp), Q its old rest orientation:
// r' = Q_parent r Q^-1, t' = Q_parent t.
Pose bakedPose(const Skeleton& original, const Pose& pose, int shift) {
    Pose out;
    out.local.resize(std::size_t(original.size() + shift));
    for (int j = 0; j < original.size(); ++j) {
        const int p = original.joint(j).parent;
        const Quat Qp = p >= 0 ? Quat(original.restWorld(p).rotation()) : Quat::Identity();
        const Quat Q(original.restWorld(j).rotation());
        Transform& t = out.local[std::size_t(j + shift)];
        t.rotation = (Qp * pose[j].rotation * Q.conjugate()).normalized();
        t.translation = Qp * pose[j].translation;
        t.scale = pose[j].scale;
    }
    return out;
}

void expectSameSkinning(const CharacterPtr& a, const CharacterPtr& b, double tolerance, bool translateAndScale = true) {
    ASSERT_EQ(a->skeleton.size(), b->skeleton.size());
    ASSERT_EQ(a->mesh.vertexCount(), b->mesh.vertexCount());
    for (unsigned seed : {0u, 1u, 2u, 3u}) {
        const Pose pose = seed == 0 ? Pose::rest(a->skeleton) : iotest::randomPose(a->skeleton, seed, 0.8f, translateAndScale);
        Pose other = Pose::rest(b->skeleton);
        for (int j = 0; j < pose.size(); ++j) other[j] = pose[j];
        EXPECT_LT(relativeError(iotest::skinned(a, pose), iotest::skinned(b, other)), tolerance) << "pose " << seed;
    }
}

}  // namespace

TEST(GltfRoundTrip, CourseToGltfToCourse) {
    SKIP_WITHOUT_COURSE_DATA();
    for (int model = 1; model <= 4; ++model) {
        SCOPED_TRACE(model);
        const CharacterPtr course = loadCourseModel(model);
        const Asset gltf = throughGltf(assetOf(course), "Model" + std::to_string(model) + ".glb");
        ASSERT_EQ(gltf.characters.size(), 1u);
        const CharacterPtr g = gltf.characters[0];
        EXPECT_EQ(g->mesh.vertexCount(), course->mesh.vertexCount());
        for (int j = 0; j < course->skeleton.size(); ++j) EXPECT_EQ(g->skeleton.joint(j).name, course->skeleton.joint(j).name);
        expectSameSkinning(course, g, 1e-6);
        std::vector<std::string> notes;
        const CharacterPtr back = throughCourse(g, notes);
        EXPECT_TRUE(notes.empty()) << notes.front();
        expectSameSkinning(course, back, 1e-6);
    }
}

TEST(GltfRoundTrip, GltfToGltfKeepsSkinningClipsAndMaterials) {
    iotest::ScratchDir dir;
    const testgltf::File f = testgltf::richCharacter();
    const Asset in = loadAsset(AssetSpec::fromArgument(f.write(dir.str(), "rich.glb")));
    for (const char* name : {"rich-again.glb", "rich-again.gltf"}) {
        SCOPED_TRACE(name);
        const Asset out = throughGltf(in, name);
        const CharacterPtr a = in.characters[0], b = out.characters[0];
        for (int j = 0; j < a->skeleton.size(); ++j) EXPECT_EQ(b->skeleton.joint(j).name, a->skeleton.joint(j).name);
        expectSameSkinning(a, b, 1e-6);
        EXPECT_EQ(b->weights.maxInfluences(), 8);
        ASSERT_EQ(b->materials.size(), 2u);
        EXPECT_TRUE(b->materials[1].baseColor.isApprox(a->materials[1].baseColor));
        ASSERT_TRUE(b->materials[0].baseColorTexture);
        EXPECT_EQ(b->materials[0].baseColorTexture->rgba, a->materials[0].baseColorTexture->rgba);
        ASSERT_EQ(b->mesh.uvs.size(), a->mesh.uvs.size());
        for (std::size_t v = 0; v < a->mesh.uvs.size(); ++v) EXPECT_TRUE(b->mesh.uvs[v].isApprox(a->mesh.uvs[v], 1e-6f));
        ASSERT_EQ(b->mesh.parts.size(), a->mesh.parts.size());
        for (std::size_t p = 0; p < a->mesh.parts.size(); ++p) {
            EXPECT_EQ(b->mesh.parts[p].material, a->mesh.parts[p].material);
            EXPECT_EQ(b->mesh.parts[p].triangleCount, a->mesh.parts[p].triangleCount);
        }
        // The clip, key for key.
        ASSERT_EQ(out.clips.size(), 1u);
        const Clip &ca = *in.clips[0], &cb = *out.clips[0];
        EXPECT_EQ(cb.name, ca.name);
        EXPECT_FLOAT_EQ(cb.duration, ca.duration);
        ASSERT_EQ(cb.tracks.size(), ca.tracks.size());
        for (const JointTrack& ta : ca.tracks) {
            const JointTrack* tb = nullptr;
            for (const JointTrack& t : cb.tracks)
                if (t.joint == ta.joint) tb = &t;
            ASSERT_TRUE(tb) << ta.joint;
            EXPECT_EQ(tb->translation.times, ta.translation.times);
            EXPECT_EQ(tb->rotation.interpolation, ta.rotation.interpolation);
            for (int k = 0; k < ta.rotation.size(); ++k) {
                EXPECT_TRUE(tb->rotation.values[std::size_t(k)].coeffs().isApprox(ta.rotation.values[std::size_t(k)].coeffs(), 1e-6f));
                if (!ta.rotation.inTangents.empty()) {
                    EXPECT_TRUE(tb->rotation.inTangents[std::size_t(k)].coeffs().isApprox(ta.rotation.inTangents[std::size_t(k)].coeffs()));
                }
            }
            EXPECT_EQ(tb->scale.values.size(), ta.scale.values.size());
        }
    }
}

TEST(GltfRoundTrip, EverySkinOfAFileAndOneOnRequest) {
    iotest::ScratchDir dir;
    const Asset in = loadAsset(AssetSpec::fromArgument(testgltf::twoSkins().write(dir.str(), "two.gltf")));
    const Asset all = throughGltf(in, "two-skins.glb");
    ASSERT_EQ(all.characters.size(), 2u);
    EXPECT_FALSE(all.characters[1]->hasMesh());
    expectSameSkinning(in.characters[0], all.characters[0], 1e-6);
    GltfWriteOptions second;
    second.character = 1;
    const Asset one = throughGltf(in, "two-skins-second.glb", second);
    // A skeleton without a mesh keeps its skin in glTF, and comes back as a skeleton.
    ASSERT_EQ(one.characters.size(), 1u);
    EXPECT_FALSE(one.characters[0]->hasMesh());
    EXPECT_EQ(one.characters[0]->skeleton.joint(1).name, "B1");
}

TEST(GltfRoundTrip, GltfToCourseBakesRestRotations) {
    // The rich file without its scales, bound at its rest pose and then moved as a whole:
    // rest rotations, nodes above and between joints, 8 influences, byte weights, a mesh
    // bound away from the rest pose. All of it can be baked.
    iotest::ScratchDir dir;
    testgltf::File f = testgltf::richCharacter();
    for (auto& node : f.json["nodes"]) node.erase("scale");
    const CharacterPtr loaded = loadAsset(AssetSpec::fromArgument(f.write(dir.str(), "noscale.glb"))).characters[0];
    auto moved = std::make_shared<Character>(*boundAtRest(loaded));
    const Affine shift(Eigen::Translation3f(0.3f, -0.2f, 0.1f));
    for (Affine& b : moved->inverseBinds) b = b * shift;
    for (Vec3& p : moved->mesh.positions) p = shift.inverse() * p;
    const CharacterPtr original = throughGltf(assetOf(moved), "bakeable.glb").characters[0];

    std::vector<std::string> notes;
    const CharacterPtr baked = throughCourse(original, notes);
    // Joint 0 (Spine) carries weight too: a new joint 0 comes first.
    ASSERT_EQ(notes.size(), 3u);
    EXPECT_NE(notes[0].find("bound away from the rest pose"), std::string::npos) << notes[0];
    EXPECT_NE(notes[1].find("rest rotations: baked"), std::string::npos) << notes[1];
    EXPECT_NE(notes[2].find("a new unweighted joint 0 'Armature_course0'"), std::string::npos) << notes[2];
    ASSERT_EQ(baked->skeleton.size(), original->skeleton.size() + 1);
    for (int j = 0; j < original->skeleton.size(); ++j) {
        EXPECT_EQ(baked->skeleton.joint(j + 1).name, original->skeleton.joint(j).name);
        EXPECT_TRUE(baked->skeleton.joint(j + 1).rest.rotation.isApprox(Quat::Identity()));
        EXPECT_TRUE(baked->skeleton.restWorld(j + 1).translation().isApprox(original->skeleton.restWorld(j).translation(), 1e-5f));
    }
    for (unsigned seed : {0u, 1u, 2u, 3u}) {
        const Pose pose = seed == 0 ? Pose::rest(original->skeleton) : iotest::randomPose(original->skeleton, seed, 0.8f);
        EXPECT_LT(relativeError(iotest::skinned(original, pose), iotest::skinned(baked, bakedPose(original->skeleton, pose, 1))),
                  1e-5)
            << seed;
    }
}

TEST(GltfRoundTrip, CourseFilesMakeRoomForWeightsOnJointZero) {
    // The built-in humanoid's root owns bones, so joint 0 carries weight: the course files
    // get a new joint 0 and everything else moves up one.
    const CharacterPtr humanoid = makeBuiltinCharacter("humanoid");
    std::vector<std::string> notes;
    const CharacterPtr back = throughCourse(humanoid, notes);
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("a new unweighted joint 0"), std::string::npos);
    ASSERT_EQ(back->skeleton.size(), humanoid->skeleton.size() + 1);
    for (unsigned seed : {0u, 1u, 2u}) {
        const Pose pose = seed == 0 ? Pose::rest(humanoid->skeleton) : iotest::randomPose(humanoid->skeleton, seed, 0.6f);
        EXPECT_LT(relativeError(iotest::skinned(humanoid, pose), iotest::skinned(back, bakedPose(humanoid->skeleton, pose, 1))), 1e-5);
    }
}

TEST(GltfRoundTrip, WhatTheCourseFormatCannotHoldIsRefusedWithTheReason) {
    iotest::ScratchDir dir;
    const CharacterPtr scaled = loadAsset(AssetSpec::fromArgument(testgltf::richCharacter().write(dir.str(), "rich.glb"))).characters[0];
    std::vector<std::string> notes;
    try {
        courseCompatible(*scaled, notes);
        ADD_FAILURE() << "baked a scaled rig";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("'Head' has the rest scale (1, 1.1, 0.9)"), std::string::npos) << e.what();
    }
    testgltf::File f = testgltf::richCharacter();
    for (auto& node : f.json["nodes"]) node.erase("scale");
    const CharacterPtr bentBind = loadAsset(AssetSpec::fromArgument(f.write(dir.str(), "noscale.glb"))).characters[0];
    try {
        courseCompatible(*bentBind, notes);
        ADD_FAILURE() << "baked a rig bound in two poses";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("was bound in another pose than joint"), std::string::npos) << e.what();
    }
    // Nothing was written.
    EXPECT_THROW(writeCourseFiles(*scaled, dir / "refused", notes), std::invalid_argument);
    EXPECT_FALSE(std::filesystem::exists(dir / "refused.skel"));
}

TEST(GltfWriter, BuiltinsWithTheirUvsAndManyJoints) {
    for (const std::string& name : builtinCharacterNames()) {
        SCOPED_TRACE(name);
        const CharacterPtr c = makeBuiltinCharacter(name);
        const Asset out = throughGltf(assetOf(c), name + ".glb");
        const CharacterPtr g = out.characters[0];
        // Vertices on UV seams are split for glTF; the mesh's own come first, in order.
        ASSERT_GE(g->mesh.vertexCount(), c->mesh.vertexCount());
        for (int v = 0; v < c->mesh.vertexCount(); ++v)
            ASSERT_TRUE(g->mesh.positions[std::size_t(v)].isApprox(c->mesh.positions[std::size_t(v)])) << v;
        Pose pose = iotest::randomPose(c->skeleton, 5, 0.6f);
        const std::vector<Vec3> a = iotest::skinned(c, pose), b = iotest::skinned(g, pose);
        EXPECT_LT(relativeError(a, std::vector<Vec3>(b.begin(), b.begin() + long(a.size()))), 1e-6);
    }
}

TEST(GltfWriter, WeightsSumToOneInSetsOfFourAndWideJointIndices) {
    // 300 joints in a chain, every vertex on five of them with uneven weights.
    auto c = std::make_shared<Character>();
    c->name = "chain";
    std::vector<Joint> joints(300);
    for (int j = 0; j < 300; ++j) {
        joints[std::size_t(j)].name = "j" + std::to_string(j);
        joints[std::size_t(j)].parent = j - 1;
        joints[std::size_t(j)].rest.translation = Vec3(0, j ? 0.01f : 0.0f, 0);
    }
    c->skeleton = Skeleton::fromJoints(joints);
    c->inverseBinds = inverseBindsFromRest(c->skeleton);
    for (int v = 0; v < 300; ++v) {
        c->mesh.positions.push_back(Vec3(0.1f * (v % 2), 0.01f * v, 0.1f * (v % 3)));
        std::vector<std::pair<std::uint32_t, float>> row;
        for (int k = 0; k < 5; ++k) row.emplace_back(std::uint32_t((v + 37 * k) % 300), 0.1f + 0.3f * k / 7.0f);
        c->weights.addRow(row);
    }
    normalizeRows(c->weights, 0);
    for (int t = 0; t + 2 < 300; t += 3) c->mesh.triangles.push_back({std::uint32_t(t), std::uint32_t(t + 1), std::uint32_t(t + 2)});
    const std::vector<std::uint8_t> bytes = encodeGltf(assetOf(c), {});
    const Asset back = throughGltf(assetOf(c), "chain300.glb");
    expectSameSkinning(c, back.characters[0], 1e-6, false);
    EXPECT_EQ(back.characters[0]->weights.maxInfluences(), 5);
    // The JSON says: two sets, unsigned short joints.
    const std::uint32_t jsonLength = std::uint32_t(bytes[12]) | std::uint32_t(bytes[13]) << 8 | std::uint32_t(bytes[14]) << 16;
    const auto json = gltf::Json::parse(std::string(bytes.begin() + 20, bytes.begin() + 20 + jsonLength));
    const auto& attributes = json["meshes"][0]["primitives"][0]["attributes"];
    EXPECT_TRUE(attributes.contains("JOINTS_1"));
    EXPECT_FALSE(attributes.contains("JOINTS_2"));
    EXPECT_EQ(json["accessors"][attributes["JOINTS_0"].get<int>()]["componentType"], 5123);
}
