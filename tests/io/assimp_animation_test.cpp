// Assimp's animations as clips: a Collada file written by hand (tests/io/data/
// two_bone_walk.dae, Z up in centimeters, two clips of matrix keys) sampled at its key times
// against the file's own matrices, and FK against hand-multiplied transforms; scenes built in
// memory for what no exporter writes: FBX axes and units on an animated root (turning and
// mirroring), ticks at Assimp's default rate, channels for unknown nodes, bad keys.
#include <gtest/gtest.h>

#include <assimp/scene.h>

#include <fstream>
#include <sstream>

#include "core/anim/clip_evaluation.hpp"
#include "core/error.hpp"
#include "core/io/assimp/assimp_reader.hpp"
#include "core/io/format_registry.hpp"
#include "core/scene/instance.hpp"

using namespace marionette;

namespace {

const std::string kWalk = std::string(MARIONETTE_IO_TEST_DATA) + "/two_bone_walk.dae";

// A Collada matrix as the file writes it: row by row.
Affine rowMajor(std::initializer_list<float> v) {
    Affine a = Affine::Identity();
    auto it = v.begin();
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) a.matrix()(r, c) = *it++;
    return a;
}

// The file's keys (see its comments), and Foot's rest.
const Affine kHips0 = rowMajor({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 10});
const Affine kHips05 = rowMajor({0, -1, 0, 2, 1, 0, 0, 0, 0, 0, 1, 10});
const Affine kHips125 = rowMajor({1, 0, 0, 4, 0, 0, -1, 0, 0, 1, 0, 10});
const Affine kKnee0 = rowMajor({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, -5});
const Affine kKnee125 = rowMajor({0.75f, 0, 0.866025404f, 0, 0, 1, 0, 0, -1.299038106f, 0, 0.5f, -5});
const Affine kKick04 = rowMajor({1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, -5});
const Affine kFootRest = rowMajor({1, 0, 0, 0, 0, 1, 0, 3, 0, 0, 1, -4});

// Collada's Z up in centimeters, seen in glTF's Y up meters: x stays, z becomes y, y becomes -z.
Affine zUpCentimetersToGltf() {
    Affine a = Affine::Identity();
    a.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;
    a.linear() *= 0.01f;
    return a;
}

void expectNear(const Affine& got, const Affine& want, double tol, const std::string& what) {
    EXPECT_LE((got.matrix() - want.matrix()).cwiseAbs().maxCoeff(), tol) << what << "\ngot\n"
                                                                        << got.matrix() << "\nwant\n"
                                                                        << want.matrix();
}

const Clip& clipNamed(const Asset& a, const std::string& name) {
    for (const ClipPtr& c : a.clips)
        if (c->name == name) return *c;
    ADD_FAILURE() << "no clip " << name;
    static const Clip none;
    return none;
}

}  // namespace

TEST(AssimpAnimation, ColladaClipsAreNamedAsInTheFileWithTheirDurations) {
    const Asset a = loadAsset(AssetSpec::fromArgument(kWalk));
    ASSERT_EQ(a.clips.size(), 2u);
    EXPECT_EQ(a.clips[0]->name, "Walk");
    EXPECT_EQ(a.clips[1]->name, "Kick");
    EXPECT_NEAR(a.clips[0]->duration, 1.25, 1e-6);
    EXPECT_NEAR(a.clips[1]->duration, 0.4, 1e-6);
    std::string facts;
    for (const auto& f : a.facts) facts += f + "\n";
    EXPECT_NE(facts.find("animations: 2 (Walk, 1.25 s; Kick, 0.4 s)"), std::string::npos) << facts;
    ASSERT_EQ(a.characters.size(), 1u);
    EXPECT_TRUE(a.characters[0]->warnings.empty()) << a.characters[0]->warnings.front();
}

TEST(AssimpAnimation, SamplesAtKeyTimesAreTheFilesMatrices) {
    const Asset a = loadAsset(AssetSpec::fromArgument(kWalk));
    ASSERT_EQ(a.characters.size(), 1u);
    const Skeleton& s = a.characters[0]->skeleton;
    const int hips = s.find("Hips"), knee = s.find("Knee"), foot = s.find("Foot");
    ASSERT_GE(hips, 0);
    ASSERT_GE(knee, 0);
    ASSERT_GE(foot, 0);
    struct Key {
        const char* clip;
        float time;
        int joint;
        Affine local;
    };
    for (const Key& k : {Key{"Walk", 0.0f, hips, kHips0}, Key{"Walk", 0.5f, hips, kHips05}, Key{"Walk", 1.25f, hips, kHips125},
                         Key{"Walk", 0.0f, knee, kKnee0}, Key{"Walk", 1.25f, knee, kKnee125}, Key{"Kick", 0.0f, knee, kKnee0},
                         Key{"Kick", 0.4f, knee, kKick04}}) {
        const Pose p = evaluateClip(clipNamed(a, k.clip), s, k.time);
        expectNear(p.local[std::size_t(k.joint)].matrix(), k.local, 1e-5,
                   std::string(k.clip) + " at " + std::to_string(k.time) + ", " + s.joint(k.joint).name);
    }
    // Between keys, linear: Hips halfway from rest to its 0.5 s key is (1 0 10), turned 45
    // degrees about Z.
    const Pose between = evaluateClip(clipNamed(a, "Walk"), s, 0.25f);
    Affine halfway = Affine::Identity();
    halfway.linear() = Eigen::AngleAxisf(float(M_PI / 4), Vec3::UnitZ()).toRotationMatrix();
    halfway.translation() = Vec3(1, 0, 10);
    expectNear(between.local[std::size_t(hips)].matrix(), halfway, 1e-5, "Walk at 0.25, Hips");
}

TEST(AssimpAnimation, JointPositionsAfterFkAreTheHandMultipliedOnes) {
    const Asset a = loadAsset(AssetSpec::fromArgument(kWalk));
    ASSERT_EQ(a.characters.size(), 1u);
    const CharacterPtr c = a.characters[0];
    const Skeleton& s = c->skeleton;
    const Affine toGltf = zUpCentimetersToGltf();
    struct Frame {
        const char* clip;
        float time;
        Affine hips, knee;
    };
    for (const Frame& f : {Frame{"Walk", 0.0f, kHips0, kKnee0}, Frame{"Walk", 1.25f, kHips125, kKnee125},
                           Frame{"Kick", 0.4f, kHips0, kKick04}}) {
        Instance i(c);
        i.setPose(evaluateClip(clipNamed(a, f.clip), s, f.time));
        const AffineList& world = i.jointWorld();
        const std::string at = std::string(f.clip) + " at " + std::to_string(f.time);
        const Affine hips = toGltf * f.hips, knee = hips * f.knee, foot = knee * kFootRest;
        EXPECT_LE((world[s.find("Hips")].translation() - hips.translation()).norm(), 1e-5) << at;
        EXPECT_LE((world[s.find("Knee")].translation() - knee.translation()).norm(), 1e-5) << at;
        EXPECT_LE((world[s.find("Foot")].translation() - foot.translation()).norm(), 1e-5) << at;
        expectNear(world[s.find("Knee")], knee, 1e-5, at + ", Knee's world transform");
    }
}

TEST(AssimpAnimation, ABrokenFileGivesAssimpsMessagePrefixedByTheFile) {
    std::ifstream in(kWalk);
    std::stringstream text;
    text << in.rdbuf();
    const std::string half = text.str().substr(0, text.str().size() / 2);
    const std::string path = ::testing::TempDir() + "half_walk.dae";
    std::ofstream(path) << half;
    try {
        loadAsset(AssetSpec::fromArgument(path));
        ADD_FAILURE() << "loaded half a file";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path + ": Assimp: ", 0), 0u) << e.what();
    }
}

namespace {

aiMatrix4x4 toAi(const Affine& a) {
    const Mat4 m = a.matrix();
    return aiMatrix4x4(m(0, 0), m(0, 1), m(0, 2), m(0, 3), m(1, 0), m(1, 1), m(1, 2), m(1, 3), m(2, 0), m(2, 1), m(2, 2),
                       m(2, 3), 0, 0, 0, 1);
}

aiNode* node(const char* name, const Affine& local, std::vector<aiNode*> children = {}) {
    auto* n = new aiNode(name);
    n->mTransformation = toAi(local);
    n->mNumChildren = unsigned(children.size());
    n->mChildren = children.empty() ? nullptr : new aiNode*[children.size()];
    for (std::size_t i = 0; i < children.size(); ++i) {
        n->mChildren[i] = children[i];
        children[i]->mParent = n;
    }
    return n;
}

Affine trs(const Vec3& t, const Quat& r, float s = 1.0f) {
    return composeTRS(t, r, Vec3::Constant(s));
}

// Keys of one channel: times in ticks, and the transform at each.
struct ChannelKeys {
    const char* node;
    std::vector<double> ticks;
    std::vector<Vec3> t;
    std::vector<Quat> r;
    std::vector<float> s;
};

aiNodeAnim* channel(const ChannelKeys& k) {
    auto* c = new aiNodeAnim();
    c->mNodeName = k.node;
    const unsigned n = unsigned(k.ticks.size());
    c->mNumPositionKeys = c->mNumRotationKeys = c->mNumScalingKeys = n;
    c->mPositionKeys = new aiVectorKey[n];
    c->mRotationKeys = new aiQuatKey[n];
    c->mScalingKeys = new aiVectorKey[n];
    for (unsigned i = 0; i < n; ++i) {
        c->mPositionKeys[i] = aiVectorKey(k.ticks[i], aiVector3D(k.t[i].x(), k.t[i].y(), k.t[i].z()));
        c->mRotationKeys[i] = aiQuatKey(k.ticks[i], aiQuaternion(k.r[i].w(), k.r[i].x(), k.r[i].y(), k.r[i].z()));
        c->mScalingKeys[i] = aiVectorKey(k.ticks[i], aiVector3D(k.s[i], k.s[i], k.s[i]));
    }
    return c;
}

const Quat kTurnY(Eigen::AngleAxisf(0.7f, Vec3::UnitY()));
const Quat kTurnX(Eigen::AngleAxisf(-0.4f, Vec3::UnitX()));
const Quat kTurnZ(Eigen::AngleAxisf(1.1f, Vec3(1, 2, 3).normalized()));

// A scene as Assimp's FBX importer leaves it: "Scene" (the root, animated too) > Hips > Knee,
// a mesh node "Body" with one bone each for Hips and Knee, and one animation at 0 ticks a
// second (so Assimp's default, 25) with channels for Scene, Hips, an unknown node "Ghost"
// and the mesh node "Body". `axes`: the FBX UpAxis, FrontAxis and its sign (CoordAxis X+).
std::unique_ptr<aiScene> animatedScene(int up, int front, int frontSign) {
    auto scene = std::make_unique<aiScene>();
    aiNode* knee = node("Knee", trs(Vec3(0, -40, 0), Quat::Identity()));
    aiNode* hips = node("Hips", trs(Vec3(0, 90, 0), Quat::Identity()), {knee});
    aiNode* body = node("Body", Affine::Identity());
    body->mNumMeshes = 1;
    body->mMeshes = new unsigned[1]{0};
    scene->mRootNode = node("Scene", Affine::Identity(), {hips, body});

    auto* mesh = new aiMesh();
    mesh->mName = "body";
    mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    mesh->mNumVertices = 3;
    mesh->mVertices = new aiVector3D[3]{{0, 90, 0}, {10, 50, 0}, {0, 50, 10}};
    mesh->mNumFaces = 1;
    mesh->mFaces = new aiFace[1];
    mesh->mFaces[0].mNumIndices = 3;
    mesh->mFaces[0].mIndices = new unsigned[3]{0, 1, 2};
    mesh->mNumBones = 2;
    mesh->mBones = new aiBone*[2];
    const char* names[] = {"Hips", "Knee"};
    const Affine binds[] = {trs(Vec3(0, -90, 0), Quat::Identity()), trs(Vec3(0, -50, 0), Quat::Identity())};
    for (int b = 0; b < 2; ++b) {
        auto* bone = new aiBone();
        bone->mName = names[b];
        bone->mOffsetMatrix = toAi(binds[b]);
        bone->mNumWeights = b == 0 ? 1 : 2;
        bone->mWeights = new aiVertexWeight[bone->mNumWeights];
        for (unsigned w = 0; w < bone->mNumWeights; ++w) bone->mWeights[w] = aiVertexWeight(b == 0 ? 0 : 1 + w, 1.0f);
        mesh->mBones[b] = bone;
    }
    scene->mNumMeshes = 1;
    scene->mMeshes = new aiMesh*[1]{mesh};
    scene->mNumMaterials = 1;
    scene->mMaterials = new aiMaterial*[1]{new aiMaterial()};

    auto* anim = new aiAnimation();
    anim->mName = "Swing";
    anim->mTicksPerSecond = 0;
    anim->mDuration = 25;
    const std::vector<ChannelKeys> keys = {
        {"Scene", {0, 12.5, 25}, {Vec3(0, 0, 0), Vec3(5, 0, 1), Vec3(10, 2, 0)}, {Quat::Identity(), kTurnZ, kTurnY}, {1, 1, 1}},
        {"Hips", {0, 25}, {Vec3(0, 90, 0), Vec3(3, 85, -2)}, {Quat::Identity(), kTurnX}, {1, 2}},
        {"Ghost", {0}, {Vec3(1, 1, 1)}, {Quat::Identity()}, {1}},
        {"Body", {0}, {Vec3(1, 1, 1)}, {Quat::Identity()}, {1}},
    };
    anim->mNumChannels = unsigned(keys.size());
    anim->mChannels = new aiNodeAnim*[keys.size()];
    for (std::size_t i = 0; i < keys.size(); ++i) anim->mChannels[i] = channel(keys[i]);
    scene->mNumAnimations = 1;
    scene->mAnimations = new aiAnimation*[1]{anim};

    scene->mMetaData = aiMetadata::Alloc(6);
    scene->mMetaData->Set(0, "UpAxis", std::int32_t(up));
    scene->mMetaData->Set(1, "UpAxisSign", std::int32_t(1));
    scene->mMetaData->Set(2, "FrontAxis", std::int32_t(front));
    scene->mMetaData->Set(3, "FrontAxisSign", std::int32_t(frontSign));
    scene->mMetaData->Set(4, "CoordAxis", std::int32_t(0));
    scene->mMetaData->Set(5, "UnitScaleFactor", double(1.0));  // centimeters
    return scene;
}

AssetSpec fbxNamed(const std::string& name) {
    AssetSpec spec;
    spec.model = name;
    return spec;
}

}  // namespace

TEST(AssimpAnimation, AnAnimatedFbxRootIsConvertedLikeItsRestTurnedOrMirrored) {
    // Y up (nothing to turn), Z up front -Y (a turn) and Z up front +Y (a mirror), all in
    // centimeters. At each key, the joints sit where Assimp's node transforms put them,
    // brought to glTF's axes and meters.
    struct Axes {
        int up, front, frontSign;
        Mat3 basis;  // rows: glTF's X, Y, Z in the file's terms
    };
    Mat3 yUp = Mat3::Identity(), zUp, zUpMirrored;
    zUp << 1, 0, 0, 0, 0, 1, 0, -1, 0;
    zUpMirrored << 1, 0, 0, 0, 0, 1, 0, 1, 0;
    for (const Axes& axes : {Axes{1, 2, 1, yUp}, Axes{2, 1, -1, zUp}, Axes{2, 1, 1, zUpMirrored}}) {
        SCOPED_TRACE("up " + std::to_string(axes.up) + ", front " + std::to_string(axes.frontSign * (axes.front + 1)));
        const auto scene = animatedScene(axes.up, axes.front, axes.frontSign);
        const Asset a = readAssimpScene(*scene, fbxNamed("swing.fbx"));
        ASSERT_EQ(a.clips.size(), 1u);
        const Clip& clip = *a.clips[0];
        EXPECT_EQ(clip.name, "Swing");
        EXPECT_NEAR(clip.duration, 1.0, 1e-6);  // 25 ticks at Assimp's default 25 a second
        Affine toGltf = Affine::Identity();
        toGltf.linear() = 0.01f * axes.basis;
        const CharacterPtr c = a.characters[0];
        const Skeleton& s = c->skeleton;
        struct At {
            float seconds;
            Affine scene, hips;
        };
        const Affine knee = trs(Vec3(0, -40, 0), Quat::Identity());
        const Affine hipsHalf = composeTRS(Vec3(1.5f, 87.5f, -1.0f), Quat::Identity().slerp(0.5f, kTurnX), Vec3::Constant(1.5f));
        for (const At& at : {At{0.0f, Affine::Identity(), trs(Vec3(0, 90, 0), Quat::Identity())},
                             At{0.5f, trs(Vec3(5, 0, 1), kTurnZ), hipsHalf},
                             At{1.0f, trs(Vec3(10, 2, 0), kTurnY), trs(Vec3(3, 85, -2), kTurnX, 2)}}) {
            Instance i(c);
            i.setPose(evaluateClip(clip, s, at.seconds));
            const AffineList& world = i.jointWorld();
            const Affine hips = toGltf * at.scene * at.hips;
            const std::string when = "at " + std::to_string(at.seconds) + " s";
            EXPECT_LE((world[s.find("Hips")].translation() - hips.translation()).norm(), 1e-5) << when;
            EXPECT_LE((world[s.find("Knee")].translation() - (hips * knee).translation()).norm(), 1e-5) << when;
            expectNear(world[s.find("Knee")], hips * knee, 1e-5, when + ", Knee's world transform");
        }
        // Ghost and Body drive nothing, and say so.
        EXPECT_EQ(clip.tracks.size(), 2u);
        std::string warnings;
        for (const auto& w : c->warnings) warnings += w + "\n";
        EXPECT_NE(warnings.find("swing.fbx: animation 'Swing': channels for nodes the scene does not have, left out: 'Ghost'"),
                  std::string::npos)
            << warnings;
        EXPECT_NE(warnings.find("channels for nodes outside the skeleton (meshes, other objects), left out: 'Body'"),
                  std::string::npos)
            << warnings;
    }
}

TEST(AssimpAnimation, KeysThatAreNotFiniteAreRefusedAndOutOfOrderOnesReported) {
    {
        const auto scene = animatedScene(1, 2, 1);
        scene->mAnimations[0]->mChannels[1]->mPositionKeys[1].mValue.y = std::numeric_limits<float>::quiet_NaN();
        try {
            readAssimpScene(*scene, fbxNamed("nan.fbx"));
            ADD_FAILURE() << "read a NaN key";
        } catch (const InputError& e) {
            EXPECT_STREQ(e.what(), "nan.fbx: animation 'Swing', node 'Hips': position key 1 is not finite");
        }
    }
    {
        const auto scene = animatedScene(1, 2, 1);
        scene->mAnimations[0]->mChannels[1]->mRotationKeys[0].mValue = aiQuaternion(0, 0, 0, 0);
        EXPECT_THROW(readAssimpScene(*scene, fbxNamed("zero.fbx")), InputError);
    }
    {
        const auto scene = animatedScene(1, 2, 1);
        scene->mAnimations[0]->mChannels[0]->mPositionKeys[2].mTime = 12.5;  // the same time as key 1
        const Asset a = readAssimpScene(*scene, fbxNamed("order.fbx"));
        std::string warnings;
        for (const auto& w : a.characters[0]->warnings) warnings += w + "\n";
        EXPECT_NE(warnings.find("1 keys that do not come after the previous key of their channel, left out"), std::string::npos)
            << warnings;
        EXPECT_EQ(a.clips[0]->tracks[0].translation.size(), 2);
    }
}
