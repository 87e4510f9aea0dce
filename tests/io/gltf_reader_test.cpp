// glTF import: the hand-made files of test_gltf.hpp read back into characters whose
// skinned vertices agree with the spec's definition, in the convention's vertex order; and
// every kind of bad file refused with the file and a JSON pointer.
#include <gtest/gtest.h>

#include <fstream>

#include "core/error.hpp"
#include "core/io/gltf/gltf_reader.hpp"
#include "io_test_support.hpp"
#include "test_gltf.hpp"

using namespace marionette;
using iotest::relativeError;

namespace {

Asset load(const testgltf::File& f, const std::string& name, AssetSpec spec = {}) {
    iotest::ScratchDir dir;
    spec.model = f.write(dir.str(), name);
    return loadAsset(spec);
}

// The error a file gives, as the user sees it.
std::string errorOf(const testgltf::File& f, const std::string& name = "model.gltf") {
    iotest::ScratchDir dir;
    const std::string path = f.write(dir.str(), name);
    try {
        loadAsset(AssetSpec::fromArgument(path));
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;  // starts with the file
        return what.substr(path.size() + 2);
    } catch (const std::exception& e) {
        ADD_FAILURE() << "not an InputError: " << e.what();
        return "";
    }
    ADD_FAILURE() << "loaded without an error";
    return "";
}

// A pose given as node transforms (for the truth) and as joint transforms (for Marionette).
struct NodePose {
    std::vector<Eigen::Matrix4d> nodes;
    Pose pose;
};

NodePose turnJoints(const testgltf::Truth& truth, const Character& c, unsigned seed) {
    NodePose p;
    for (const auto& n : truth.nodes) p.nodes.push_back(n.local);
    p.pose = iotest::randomPose(c.skeleton, seed, 0.8f, true);
    for (int j = 0; j < c.skeleton.size(); ++j) {
        const int node = [&] {
            for (std::size_t n = 0; n < truth.nodes.size(); ++n)
                if (truth.nodes[n].name == c.skeleton.joint(j).name) return int(n);
            return -1;
        }();
        if (node < 0) continue;
        const Transform& t = p.pose[j];
        p.nodes[std::size_t(node)] = testgltf::trs(t.translation, t.rotation.cast<double>(), t.scale);
    }
    return p;
}

}  // namespace

TEST(GltfReader, RichCharacterSkinsAsTheSpecSays) {
    const testgltf::File f = testgltf::richCharacter();
    for (const char* name : {"rich.gltf", "rich.glb"}) {
        SCOPED_TRACE(name);
        const Asset asset = load(f, name);
        ASSERT_EQ(asset.characters.size(), 1u);
        const CharacterPtr c = asset.characters[0];
        // The convention's vertex order: HeadMesh (first in the scene), then BodyMesh's
        // triangles (with sparse positions) and its strip; the points primitive is not read.
        ASSERT_EQ(c->mesh.vertexCount(), 5 + 12 + 6);
        for (int v = 0; v < c->mesh.vertexCount(); ++v)
            EXPECT_TRUE(c->mesh.positions[std::size_t(v)].isApprox(f.truth.positions[0][std::size_t(v)], 1e-6f)) << v;
        EXPECT_EQ(c->mesh.triangleCount(), 3 + 6 + 4);
        EXPECT_EQ(c->weights.maxInfluences(), 8);
        // The rest pose: the nodes' rest TRS, skinned with the file's inverse binds (which
        // are not the rest pose's), the mesh nodes' own transforms ignored.
        const std::vector<Vec3> rest = iotest::skinned(c, Pose::rest(c->skeleton));
        EXPECT_LT(relativeError(f.truth.expectedSkinned(0), rest), 1e-6);
        for (unsigned seed : {1u, 2u, 3u}) {
            const NodePose p = turnJoints(f.truth, *c, seed);
            EXPECT_LT(relativeError(f.truth.expectedSkinned(0, p.nodes), iotest::skinned(c, p.pose)), 1e-6) << seed;
        }
    }
}

TEST(GltfReader, JointsAreTheSkinsInItsOrderThenTheNodesAboveAndBetween) {
    const Asset asset = load(testgltf::richCharacter(), "rich.gltf");
    const Skeleton& s = asset.characters[0]->skeleton;
    const std::vector<std::string> names = {"Spine", "Hips", "Head", "Arm", "Hand", "Leg", "Foot", "Toe", "Armature", "Group"};
    ASSERT_EQ(s.size(), int(names.size()));
    for (int j = 0; j < s.size(); ++j) EXPECT_EQ(s.joint(j).name, names[std::size_t(j)]);
    EXPECT_EQ(s.root(), s.find("Armature"));
    EXPECT_EQ(s.joint(s.find("Hips")).parent, s.find("Armature"));
    EXPECT_EQ(s.joint(s.find("Head")).parent, s.find("Group"));
    EXPECT_EQ(s.joint(s.find("Group")).parent, s.find("Spine"));
    // Rest rotations and scales are kept as joints' rest transforms.
    EXPECT_GT(s.joint(s.find("Arm")).rest.rotation.vec().norm(), 0.4f);
    EXPECT_NEAR(s.joint(s.find("Armature")).rest.scale.x(), 1.25f, 1e-6f);
    // The joints the skin does not name get no weight.
    const SkinWeights& w = asset.characters[0]->weights;
    for (std::uint32_t j : w.joints) EXPECT_LT(j, 8u);
}

TEST(GltfReader, MaterialsTexturesAndTheirUvSet) {
    const Asset asset = load(testgltf::richCharacter(), "rich.glb");
    const Character& c = *asset.characters[0];
    ASSERT_EQ(c.materials.size(), 2u);
    EXPECT_EQ(c.materials[0].name, "skin");
    EXPECT_TRUE(c.materials[0].baseColor.isApprox(Vec4(1, 0.8f, 0.6f, 1)));
    ASSERT_TRUE(c.materials[0].baseColorTexture);
    EXPECT_EQ(c.materials[0].baseColorTexture->width, 2);
    EXPECT_EQ(c.materials[0].baseColorTexture->rgba[4 * 1 + 1], 255);  // top right: green
    EXPECT_EQ(c.materials[0].uvSet, 1);
    EXPECT_FALSE(c.materials[1].baseColorTexture);
    // One part per triangle primitive, in order, each with its material.
    ASSERT_EQ(c.mesh.parts.size(), 3u);
    EXPECT_EQ(c.mesh.parts[0].material, -1);
    EXPECT_EQ(c.mesh.parts[1].material, 0);
    EXPECT_EQ(c.mesh.parts[2].material, 1);
    EXPECT_EQ(c.mesh.parts[1].firstTriangle, 3u);
    EXPECT_EQ(c.mesh.parts[1].triangleCount, 6u);
    // UVs of the set the texture reads (TEXCOORD_1), v flipped to point up; zeros where a
    // primitive has none.
    ASSERT_TRUE(c.mesh.hasUvs());
    ASSERT_EQ(c.mesh.uvs.size(), 23u);
    EXPECT_TRUE(c.mesh.uvs[5 + 4].isApprox(Vec2(4 / 11.0f, 1.0f - 0.5f)));
    EXPECT_TRUE(c.mesh.uvs[0].isZero());
}

TEST(GltfReader, AnimationsBecomeClipsWithTheFilesKeys) {
    const Asset asset = load(testgltf::richCharacter(), "rich.gltf");
    ASSERT_EQ(asset.clips.size(), 1u);
    const Clip& clip = *asset.clips[0];
    const Skeleton& s = asset.characters[0]->skeleton;
    EXPECT_EQ(clip.name, "Wave");
    EXPECT_FLOAT_EQ(clip.duration, 1.25f);
    ASSERT_EQ(clip.tracks.size(), 4u);  // BodyMesh's channel is not on the skeleton
    auto track = [&](const char* joint) -> const JointTrack& {
        for (const JointTrack& t : clip.tracks)
            if (t.joint == s.find(joint)) return t;
        ADD_FAILURE() << "no track for " << joint;
        return clip.tracks[0];
    };
    const JointTrack& hips = track("Hips");
    ASSERT_EQ(hips.translation.size(), 3);
    EXPECT_EQ(hips.translation.interpolation[1], Interpolation::Linear);
    EXPECT_TRUE(hips.translation.values[1].isApprox(Vec3(0, 1.2f, 0.1f)));
    const JointTrack& arm = track("Arm");
    ASSERT_EQ(arm.rotation.size(), 2);
    EXPECT_EQ(arm.rotation.interpolation[0], Interpolation::Cubic);
    ASSERT_EQ(arm.rotation.inTangents.size(), 2u);
    EXPECT_FLOAT_EQ(arm.rotation.inTangents[0].z(), 0.1f);
    EXPECT_FLOAT_EQ(arm.rotation.outTangents[0].z(), -0.2f);
    EXPECT_FLOAT_EQ(arm.rotation.outTangents[0].w(), 0.1f);
    EXPECT_FLOAT_EQ(arm.rotation.times[1], 1.0f);
    const JointTrack& head = track("Head");
    EXPECT_EQ(head.scale.interpolation[0], Interpolation::Step);
    EXPECT_TRUE(head.scale.values[1].isApprox(Vec3(1.5f, 1.5f, 1.5f)));
    EXPECT_EQ(track("Group").rotation.size(), 3);  // a non-joint node of the skeleton animates too
    bool said = false;
    for (const auto& fact : asset.facts) said |= fact.find("1 animation channel on nodes outside") != std::string::npos;
    EXPECT_TRUE(said);
}

TEST(GltfReader, EverySkinIsACharacterAndASkinWithoutAMeshIsASkeleton) {
    const testgltf::File f = testgltf::twoSkins();
    const Asset asset = load(f, "two.gltf");
    ASSERT_EQ(asset.characters.size(), 2u);
    EXPECT_EQ(asset.characters[0]->name, "two Alpha");
    EXPECT_EQ(asset.characters[1]->name, "two Beta");
    EXPECT_TRUE(asset.characters[0]->hasMesh());
    EXPECT_FALSE(asset.characters[1]->hasMesh());
    EXPECT_EQ(asset.characters[1]->skeleton.size(), 2);
    EXPECT_EQ(asset.characters[1]->skeleton.joint(0).name, "B0");
    EXPECT_LT(relativeError(f.truth.expectedSkinned(0), iotest::skinned(asset.characters[0], Pose::rest(asset.characters[0]->skeleton))), 1e-6);
    AssetSpec second;
    second.skin = 1;
    EXPECT_EQ(pickCharacter(asset, second)->name, "two Beta");
    second.skin = 2;
    EXPECT_THROW(pickCharacter(asset, second), std::invalid_argument);
}

TEST(GltfReader, MatrixNodesAndMissingInverseBinds) {
    const testgltf::File f = testgltf::matrixNodes();
    const Asset asset = load(f, "matrix.gltf");
    const CharacterPtr c = asset.characters[0];
    EXPECT_NEAR(c->skeleton.joint(0).rest.scale.x(), 2.0f, 1e-5f);
    EXPECT_TRUE(c->inverseBinds[1].matrix().isIdentity());
    EXPECT_LT(relativeError(f.truth.expectedSkinned(0), iotest::skinned(c, Pose::rest(c->skeleton))), 1e-6);
}

TEST(GltfReader, AFileWithoutSkinsIsOneRigidCharacter) {
    const testgltf::File f = testgltf::staticMesh();
    const Asset asset = load(f, "static.gltf");
    ASSERT_EQ(asset.characters.size(), 1u);
    const CharacterPtr c = asset.characters[0];
    EXPECT_EQ(c->skeleton.size(), 1);
    for (int v = 0; v < 3; ++v) EXPECT_TRUE(c->mesh.positions[std::size_t(v)].isApprox(f.truth.positions[0][std::size_t(v)], 1e-5f));
}

TEST(GltfReader, PrimitivesSharingTheirAccessorsShareTheirVertices) {
    const Asset asset = load(testgltf::sharedAccessors(), "shared.gltf");
    const Character& c = *asset.characters[0];
    EXPECT_EQ(c.mesh.vertexCount(), 4);
    EXPECT_EQ(c.mesh.triangleCount(), 2);
    ASSERT_EQ(c.mesh.parts.size(), 2u);
    EXPECT_EQ(c.mesh.parts[1].material, 1);
}

TEST(GltfReader, FactsForInfo) {
    const Asset asset = load(testgltf::richCharacter(), "rich.glb");
    std::string all;
    for (const auto& f : asset.facts) all += f + "\n";
    EXPECT_NE(all.find("binary (.glb)"), std::string::npos) << all;
    EXPECT_NE(all.find("units: meters; up axis: +Y"), std::string::npos) << all;
    EXPECT_NE(all.find("meshes: 2 (4 primitives)"), std::string::npos) << all;
    EXPECT_NE(all.find("skins: 1"), std::string::npos) << all;
    EXPECT_NE(all.find("materials: 2 (1 with a base color texture)"), std::string::npos) << all;
    EXPECT_NE(all.find("animations: 1 (Wave, 1.25 s, 4 joints)"), std::string::npos) << all;
    EXPECT_NE(all.find("1 primitive of points or lines"), std::string::npos) << all;
}

// --- bad files ---------------------------------------------------------------------------

TEST(GltfReaderErrors, AnAccessorPastItsBufferView) {
    testgltf::File f = testgltf::twoSkins();
    const int position = f.json["meshes"][0]["primitives"][0]["attributes"]["POSITION"];
    f.json["accessors"][std::size_t(position)]["count"] = 900;
    EXPECT_EQ(errorOf(f, "model.glb"),
              "/accessors/" + std::to_string(position) + ": count 900 exceeds its buffer view (4 elements)");
}

TEST(GltfReaderErrors, ABufferViewPastItsBuffer) {
    testgltf::File f = testgltf::twoSkins();
    f.json["bufferViews"][0]["byteLength"] = 100000;
    EXPECT_NE(errorOf(f).find("/bufferViews/0: bytes 0 .. 100000 exceed buffer 0"), std::string::npos);
}

TEST(GltfReaderErrors, AJointIndexOutOfRange) {
    testgltf::File f = testgltf::twoSkins();
    f.json["skins"][0]["joints"] = {0};  // the weights name joint 1 too
    f.json["skins"][0].erase("inverseBindMatrices");
    const std::string e = errorOf(f);
    EXPECT_NE(e.find("vertex 2 names joint 1, but the skin has 1 joints"), std::string::npos) << e;
}

TEST(GltfReaderErrors, NaNWeights) {
    testgltf::File f = testgltf::twoSkins();
    const int weights = f.json["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"];
    const int view = f.json["accessors"][std::size_t(weights)]["bufferView"];
    const std::size_t offset = f.json["bufferViews"][std::size_t(view)]["byteOffset"];
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::memcpy(f.bin.data() + offset + 4 * 4, &nan, 4);  // vertex 1's first weight
    const std::string e = errorOf(f);
    EXPECT_EQ(e, "/accessors/" + std::to_string(weights) + ": vertex 1 has weight NaN (weights are finite and not negative)");
}

TEST(GltfReaderErrors, ASkinThatNamesANodeTwice) {
    testgltf::File f = testgltf::twoSkins();
    f.json["skins"][0]["joints"] = {0, 1, 0};
    EXPECT_EQ(errorOf(f), "/skins/0/joints/2: node 0 is already joint 0 of this skin (a skin names each node once)");
}

TEST(GltfReaderErrors, HierarchyProblems) {
    testgltf::File cycle = testgltf::twoSkins();
    cycle.json["nodes"][1]["children"] = {0};
    EXPECT_NE(errorOf(cycle).find("cycle"), std::string::npos);
    testgltf::File twoParents = testgltf::twoSkins();
    twoParents.json["nodes"][2]["children"] = {1, 3};
    EXPECT_EQ(errorOf(twoParents), "/nodes/2/children/0: node 1 is already a child of node 0 (a node has one parent)");
    testgltf::File badChild = testgltf::twoSkins();
    badChild.json["nodes"][0]["children"] = {1, 99};
    EXPECT_NE(errorOf(badChild).find("/nodes/0/children/1: node 99 does not exist"), std::string::npos);
}

TEST(GltfReaderErrors, AccessorTypesAndReferences) {
    testgltf::File f = testgltf::twoSkins();
    f.json["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 77;
    EXPECT_NE(errorOf(f).find("/meshes/0/primitives/0/attributes/POSITION: accessor 77 does not exist"), std::string::npos);
    testgltf::File g = testgltf::twoSkins();
    g.json["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = g.json["meshes"][0]["primitives"][0]["indices"];
    EXPECT_NE(errorOf(g).find("is a SCALAR, but /meshes/0/primitives/0/attributes/POSITION needs a VEC3"), std::string::npos);
    testgltf::File h = testgltf::twoSkins();
    h.json["meshes"][0]["primitives"][0]["attributes"].erase("WEIGHTS_0");
    EXPECT_NE(errorOf(h).find("JOINTS_0 without WEIGHTS_0"), std::string::npos);
}

TEST(GltfReaderErrors, SparseIndicesPastTheCount) {
    testgltf::File f = testgltf::richCharacter();
    const int position = f.json["meshes"][0]["primitives"][0]["attributes"]["POSITION"];
    const int view = f.json["accessors"][std::size_t(position)]["sparse"]["indices"]["bufferView"];
    const std::size_t offset = f.json["bufferViews"][std::size_t(view)]["byteOffset"];
    f.bin[offset + 1] = 200;
    EXPECT_NE(errorOf(f).find("/sparse/indices: index 200 (entry 1) is past the accessor's 12 elements"), std::string::npos);
}

TEST(GltfReaderErrors, NotGltfAtAll) {
    iotest::ScratchDir dir;
    auto attempt = [&](const std::string& name, const std::string& content) {
        const std::string path = dir / name;
        std::ofstream(path, std::ios::binary) << content;
        try {
            loadAsset(AssetSpec::fromArgument(path));
            ADD_FAILURE() << name << " loaded";
        } catch (const InputError& e) {
            EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
            return std::string(e.what());
        }
        return std::string();
    };
    attempt("empty.gltf", "");
    attempt("text.gltf", "this is not json");
    attempt("truncated.glb", std::string("glTF\x02\0\0\0\xff\0\0\0", 12));
    attempt("noversion.gltf", "{\"asset\":{}}");
    const std::string draco = attempt("draco.gltf",
                                      "{\"asset\":{\"version\":\"2.0\"},\"extensionsUsed\":[\"KHR_draco_mesh_compression\"],"
                                      "\"extensionsRequired\":[\"KHR_draco_mesh_compression\"]}");
    EXPECT_NE(draco.find("/extensionsRequired/0: KHR_draco_mesh_compression is required by the file but not supported"),
              std::string::npos)
        << draco;
    const std::string missing = attempt("missing.gltf",
                                        "{\"asset\":{\"version\":\"2.0\"},\"buffers\":[{\"byteLength\":4,\"uri\":\"nowhere.bin\"}]}");
    EXPECT_NE(missing.find("nowhere.bin"), std::string::npos) << missing;
}

TEST(GltfReaderErrors, ABrokenTextureIsAWarningNotAFailure) {
    testgltf::File f = testgltf::richCharacter();
    const int view = f.json["images"][0]["bufferView"];
    const std::size_t offset = f.json["bufferViews"][std::size_t(view)]["byteOffset"];
    f.bin[offset] = 'X';  // not a PNG any more
    const Asset asset = load(f, "rich.glb");
    EXPECT_FALSE(asset.characters[0]->materials[0].baseColorTexture);
    bool warned = false;
    for (const auto& w : asset.characters[0]->warnings) warned |= w.find("/images/0") != std::string::npos;
    EXPECT_TRUE(warned);
}

TEST(GltfReaderErrors, InMemoryParsingReadsNoFiles) {
    const testgltf::File f = testgltf::twoSkins();
    const std::string text = f.gltfText();
    const Asset asset = parseGltf({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()}, "memory.gltf");
    EXPECT_EQ(asset.characters.size(), 2u);
    const std::string external = "{\"asset\":{\"version\":\"2.0\"},\"buffers\":[{\"byteLength\":4,\"uri\":\"/etc/passwd\"}]}";
    EXPECT_THROW(parseGltf({reinterpret_cast<const std::uint8_t*>(external.data()), external.size()}, "memory.gltf"),
                 InputError);
}

// Components within the float range whose float norm overflows (above about 1.8e19) are normalized
// in double, not to a zero quaternion (the same overflow that fuzz_gltf found in rotation keys).
TEST(GltfReader, AHugeNodeRotationIsNormalizedNotZeroed) {
    testgltf::File f = testgltf::twoSkins();
    f.json["nodes"][1]["rotation"] = {0.0, 0.0, 1e30, 1e30};  // 90 degrees about z; its float norm overflows
    const Asset asset = load(f, "huge_rotation.gltf");
    const Skeleton& s = asset.characters.at(0)->skeleton;
    const Eigen::Quaternionf expected(Eigen::AngleAxisf(float(M_PI / 2), Eigen::Vector3f::UnitZ()));
    const Eigen::Quaternionf& rest = s.joint(1).rest.rotation;
    EXPECT_NEAR(rest.norm(), 1.0f, 1e-6f);  // a zero quaternion's angular distance to anything is 0
    EXPECT_LT(rest.angularDistance(expected), 1e-6f);

    testgltf::File zero = testgltf::twoSkins();
    zero.json["nodes"][1]["rotation"] = {0.0, 0.0, 0.0, 0.0};
    EXPECT_EQ(errorOf(zero), "/nodes/1/rotation: is a zero quaternion, not a rotation");
}
