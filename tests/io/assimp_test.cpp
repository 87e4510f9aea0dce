// FBX and Collada through Assimp: files made by the tests with Assimp's own exporter from a
// character with rest rotations and several influences a vertex, read back with their skin
// and compared pose for pose; units and up axes brought to glTF's; Assimp's errors.
#include <gtest/gtest.h>

#include <assimp/Exporter.hpp>
#include <assimp/scene.h>

#include <fstream>

#include "core/builtin/builtin_characters.hpp"
#include "core/error.hpp"
#include "core/io/rest_binding.hpp"
#include "io_test_support.hpp"
#include "test_gltf.hpp"

using namespace marionette;
using iotest::relativeError;

namespace {

aiMatrix4x4 toAi(const Affine& a) {
    const Mat4 m = a.matrix();
    return aiMatrix4x4(m(0, 0), m(0, 1), m(0, 2), m(0, 3), m(1, 0), m(1, 1), m(1, 2), m(1, 3), m(2, 0), m(2, 1), m(2, 2),
                       m(2, 3), 0, 0, 0, 1);
}

// The character as an Assimp scene: a node per joint under the scene's root, one mesh with
// a bone per weighted joint (its offset matrix the inverse bind).
std::unique_ptr<aiScene> sceneOf(const Character& c) {
    auto scene = std::make_unique<aiScene>();
    scene->mRootNode = new aiNode("Scene");
    const Skeleton& s = c.skeleton;
    std::vector<aiNode*> nodes(std::size_t(s.size()));
    for (int j = 0; j < s.size(); ++j) {
        nodes[std::size_t(j)] = new aiNode(s.joint(j).name);
        nodes[std::size_t(j)]->mTransformation = toAi(Affine(s.restLocal(j)));
    }
    auto attach = [](aiNode* parent, std::vector<aiNode*> children) {
        parent->mNumChildren = unsigned(children.size());
        parent->mChildren = new aiNode*[children.size()];
        for (std::size_t i = 0; i < children.size(); ++i) {
            parent->mChildren[i] = children[i];
            children[i]->mParent = parent;
        }
    };
    for (int j = 0; j < s.size(); ++j) {
        std::vector<aiNode*> kids;
        for (int k : s.children(j)) kids.push_back(nodes[std::size_t(k)]);
        if (!kids.empty()) attach(nodes[std::size_t(j)], kids);
    }
    aiNode* meshNode = new aiNode("body");
    meshNode->mNumMeshes = 1;
    meshNode->mMeshes = new unsigned[1]{0};
    attach(scene->mRootNode, {nodes[std::size_t(s.root())], meshNode});

    scene->mNumMaterials = 1;
    scene->mMaterials = new aiMaterial*[1];
    scene->mMaterials[0] = new aiMaterial();
    const aiString name("clay");
    scene->mMaterials[0]->AddProperty(&name, AI_MATKEY_NAME);
    const aiColor3D color(0.8f, 0.5f, 0.3f);
    scene->mMaterials[0]->AddProperty(&color, 1, AI_MATKEY_COLOR_DIFFUSE);

    auto* mesh = new aiMesh();
    mesh->mName = aiString("body");
    mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    mesh->mNumVertices = unsigned(c.mesh.vertexCount());
    mesh->mVertices = new aiVector3D[mesh->mNumVertices];
    for (int v = 0; v < c.mesh.vertexCount(); ++v) {
        const Vec3& p = c.mesh.positions[std::size_t(v)];
        mesh->mVertices[v] = aiVector3D(p.x(), p.y(), p.z());
    }
    mesh->mNumFaces = unsigned(c.mesh.triangleCount());
    mesh->mFaces = new aiFace[mesh->mNumFaces];
    for (int t = 0; t < c.mesh.triangleCount(); ++t) {
        mesh->mFaces[t].mNumIndices = 3;
        mesh->mFaces[t].mIndices = new unsigned[3];
        for (int k = 0; k < 3; ++k) mesh->mFaces[t].mIndices[k] = c.mesh.triangles[std::size_t(t)][std::size_t(k)];
    }
    std::map<std::uint32_t, std::vector<aiVertexWeight>> perJoint;
    for (int v = 0; v < c.weights.vertexCount(); ++v)
        for (std::uint32_t k = c.weights.offsets[std::size_t(v)]; k < c.weights.offsets[std::size_t(v) + 1]; ++k)
            perJoint[c.weights.joints[k]].push_back(aiVertexWeight(unsigned(v), c.weights.weights[k]));
    mesh->mNumBones = unsigned(perJoint.size());
    mesh->mBones = new aiBone*[perJoint.size()];
    unsigned b = 0;
    for (const auto& [j, weights] : perJoint) {
        auto* bone = new aiBone();
        bone->mName = aiString(s.joint(int(j)).name);
        bone->mOffsetMatrix = toAi(c.inverseBinds[j]);
        bone->mNumWeights = unsigned(weights.size());
        bone->mWeights = new aiVertexWeight[weights.size()];
        std::copy(weights.begin(), weights.end(), bone->mWeights);
        mesh->mBones[b++] = bone;
    }
    scene->mNumMeshes = 1;
    scene->mMeshes = new aiMesh*[1]{mesh};
    return scene;
}

// A character with rest rotations, 8 influences, byte weights and binds away from the rest:
// the rich hand-made glTF.
CharacterPtr richCharacter() {
    iotest::ScratchDir dir;
    return loadCharacter(AssetSpec::fromArgument(testgltf::richCharacter().write(dir.str(), "rich.glb")));
}

// Skinned vertices of `read` (joints matched by name) against `original`'s, in some poses.
// Assimp's importers may order vertices their own way (Collada's come unindexed, and are
// joined again in face order): vertices are matched by their rest position first.
void expectSameSkinning(const CharacterPtr& original, const CharacterPtr& read, double tolerance, const Mat3& map = Mat3::Identity()) {
    ASSERT_EQ(read->mesh.vertexCount(), original->mesh.vertexCount());
    std::vector<Vec3> restA = iotest::skinned(original, Pose::rest(original->skeleton));
    for (Vec3& p : restA) p = map * p;
    const std::vector<Vec3> restB = iotest::skinned(read, Pose::rest(read->skeleton));
    const float diagonal = iotest::diagonal(restA);
    std::vector<std::size_t> match(restB.size());
    for (std::size_t v = 0; v < restB.size(); ++v) {
        std::size_t best = 0;
        for (std::size_t w = 1; w < restA.size(); ++w)
            if ((restA[w] - restB[v]).squaredNorm() < (restA[best] - restB[v]).squaredNorm()) best = w;
        ASSERT_LT((restA[best] - restB[v]).norm(), tolerance * diagonal) << "read vertex " << v << " is nowhere in the original";
        match[v] = best;
    }
    for (unsigned seed : {1u, 2u, 3u}) {
        const Pose pose = iotest::randomPose(original->skeleton, seed, 0.7f);
        Pose other = Pose::rest(read->skeleton);
        for (int j = 0; j < original->skeleton.size(); ++j) {
            const int k = read->skeleton.find(original->skeleton.joint(j).name);
            ASSERT_GE(k, 0) << original->skeleton.joint(j).name;
            // The same rotation relative to the rest, whatever rest the reader settled on.
            setJointEuler(read->skeleton, other, k, jointEuler(original->skeleton, pose, j));
        }
        const std::vector<Vec3> a = iotest::skinned(original, pose), b = iotest::skinned(read, other);
        double worst = 0;
        for (std::size_t v = 0; v < b.size(); ++v) worst = std::max(worst, double((b[v] - map * a[match[v]]).norm()));
        EXPECT_LT(worst / diagonal, tolerance) << "pose " << seed;
    }
}

CharacterPtr exportAndRead(const Character& c, const char* format, const std::string& name, Asset* asset = nullptr) {
    iotest::ScratchDir dir;
    const std::string path = dir / name;
    Assimp::Exporter exporter;
    const auto scene = sceneOf(c);
    EXPECT_EQ(exporter.Export(scene.get(), format, path), AI_SUCCESS) << exporter.GetErrorString();
    Asset a = loadAsset(AssetSpec::fromArgument(path));
    if (asset) *asset = a;
    EXPECT_EQ(a.format, "assimp");
    EXPECT_EQ(a.characters.size(), 1u);
    return a.characters.empty() ? nullptr : a.characters[0];
}

}  // namespace

TEST(Assimp, ColladaWithItsSkin) {
    const CharacterPtr original = richCharacter();
    Asset asset;
    const CharacterPtr read = exportAndRead(*original, "collada", "rich.dae", &asset);
    ASSERT_TRUE(read);
    EXPECT_EQ(read->weights.maxInfluences(), 8);
    expectSameSkinning(original, read, 1e-4);
    std::string facts;
    for (const auto& f : asset.facts) facts += f + "\n";
    EXPECT_NE(facts.find("units: meters (Collada's <unit> applied by Assimp)"), std::string::npos) << facts;
}

TEST(Assimp, FbxWithItsSkinInMeters) {
    // Assimp 5.2's binary FBX exporter writes files its own importer cannot read (block
    // offsets), so the test file is ASCII FBX. The exporter writes centimeters
    // (UnitScaleFactor 1): read back, everything is a hundredth of its size, in meters.
    // It also writes each bone's bind as its rest (not its offset matrix), so the rich
    // character goes in bound at its rest pose.
    for (const CharacterPtr& original : {boundAtRest(richCharacter()), makeBuiltinCharacter("humanoid")}) {
        SCOPED_TRACE(original->name);
        Asset asset;
        const CharacterPtr read = exportAndRead(*original, "fbxa", original->name + ".fbx", &asset);
        ASSERT_TRUE(read);
        std::string facts;
        for (const auto& f : asset.facts) facts += f + "\n";
        EXPECT_NE(facts.find("units: centimeters (FBX UnitScaleFactor 1"), std::string::npos) << facts;
        EXPECT_NE(facts.find("up axis: +Y up, front +Z in the file"), std::string::npos) << facts;
        expectSameSkinning(original, read, 1e-4, Mat3(0.01f * Mat3::Identity()));
    }
}

TEST(Assimp, AZUpFbxInMillimetersIsBroughtToYUpMeters) {
    // The same file, its global settings edited to say: Z up, front -Y (3ds Max's and
    // Blender's axes), millimeters. Read back, the data turns from Z up to Y up (X stays,
    // Y becomes Z, Z becomes -Y) and shrinks to meters.
    const CharacterPtr original = makeBuiltinCharacter("lamp");
    iotest::ScratchDir dir;
    const std::string path = dir / "lamp.fbx";
    Assimp::Exporter exporter;
    ASSERT_EQ(exporter.Export(sceneOf(*original).get(), "fbxa", path), AI_SUCCESS);
    std::ifstream in(path);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"\"UpAxis\", \"int\", \"Integer\", \"\", 1", "\"UpAxis\", \"int\", \"Integer\", \"\", 2"},
                                   {"\"FrontAxis\", \"int\", \"Integer\", \"\", 2", "\"FrontAxis\", \"int\", \"Integer\", \"\", 1"},
                                   {"\"FrontAxisSign\", \"int\", \"Integer\", \"\", 1", "\"FrontAxisSign\", \"int\", \"Integer\", \"\", -1"},
                                   {"\"UnitScaleFactor\", \"double\", \"Number\", \"\", 1", "\"UnitScaleFactor\", \"double\", \"Number\", \"\", 0.1"}}) {
        const auto at = text.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        text.replace(at, from.size(), to);
    }
    std::ofstream(path) << text;
    const Asset asset = loadAsset(AssetSpec::fromArgument(path));
    std::string facts;
    for (const auto& f : asset.facts) facts += f + "\n";
    EXPECT_NE(facts.find("units: millimeters (FBX UnitScaleFactor 0.1"), std::string::npos) << facts;
    EXPECT_NE(facts.find("up axis: +Z up, front -Y in the file, converted to +Y up, front +Z"), std::string::npos) << facts;
    Mat3 zUpToYUp;
    zUpToYUp << 1, 0, 0, 0, 0, 1, 0, -1, 0;
    expectSameSkinning(original, asset.characters[0], 1e-4, Mat3(0.001f * zUpToYUp));
}

TEST(Assimp, ErrorsAreAssimpsOwnPrefixedByTheFile) {
    iotest::ScratchDir dir;
    const std::string path = dir / "broken.fbx";
    std::ofstream(path) << "Kaydara FBX Binary  \0garbage";
    try {
        loadAsset(AssetSpec::fromArgument(path));
        ADD_FAILURE() << "loaded garbage";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path + ": Assimp: ", 0), 0u) << e.what();
    }
    EXPECT_THROW(loadAsset(AssetSpec::fromArgument(dir / "missing.dae")), InputError);
}
