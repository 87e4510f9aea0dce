// Scenes loaded from files and saved back: paths relative to the scene file, instances of
// one model sharing one loaded character, errors that name the instance, and a saved scene
// that loads as the same scene.
#include "core/io/scene/scene_loader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/anim/scene_player.hpp"
#include "core/io/gltf/gltf_writer.hpp"
#include "core/io/pose_file.hpp"
#include "core/io/text_scanner.hpp"
#include "core/scene/scene_bounds.hpp"
#include "core/scene/scene_layout.hpp"
#include "test_support.hpp"

using namespace marionette;
namespace fs = std::filesystem;

namespace {

// A fresh folder of its own for each test (the tests run in parallel).
class SceneFiles : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::path(testing::TempDir()) / ("marionette_scenes_" + std::string(info->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    std::string write(const std::string& name, const std::string& text) {
        const fs::path p = dir_ / name;
        fs::create_directories(p.parent_path());
        std::ofstream(p) << text;
        return p.string();
    }
    // Course model n as a scene file in `folder` (relative to dir_) names it.
    std::string modelFrom(const std::string& folder, int n) const {
        return relativePath(courseModel(n), (dir_ / folder).string());
    }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }

    fs::path dir_;
};

std::string jsonQuoted(const std::string& s) { return "\"" + s + "\""; }

}  // namespace

TEST_F(SceneFiles, InstancesOfOneModelShareOneLoadedCharacter) {
    // Three spellings of Model1 (relative, with a detour, absolute), and Model2.
    const std::string m1 = modelFrom("", 1);
    const std::string detour = "./sub/../" + m1;
    fs::create_directories(dir_ / "sub");
    const std::string scene = write("shared.scene", "{\"instances\": [{\"model\": " + jsonQuoted(m1) + "}, {\"model\": " +
                                                        jsonQuoted(detour) + "}, {\"model\": " + jsonQuoted(courseModel(1)) +
                                                        "}, {\"model\": " + jsonQuoted(modelFrom("", 2)) + "}]}");
    AssetCache cache;
    const Scene s = loadScene(scene, cache);
    ASSERT_EQ(s.size(), 4);
    EXPECT_EQ(cache.loads(), 2);  // one load a model
    EXPECT_EQ(s.instances[0].characterPtr().get(), s.instances[1].characterPtr().get());
    EXPECT_EQ(s.instances[0].characterPtr().get(), s.instances[2].characterPtr().get());
    EXPECT_NE(s.instances[0].characterPtr().get(), s.instances[3].characterPtr().get());
    // Each still has its own pose.
    Scene edited = s;
    edited.instances[0].setJointTransform(3, 0.5f, 0, 0);
    EXPECT_FALSE(isRestPose(edited.instances[0].character().skeleton, edited.instances[0].pose()));
    EXPECT_TRUE(isRestPose(edited.instances[1].character().skeleton, edited.instances[1].pose()));
    // A second scene through the same cache loads nothing new.
    loadScene(scene, cache);
    EXPECT_EQ(cache.loads(), 2);
}

TEST_F(SceneFiles, AHundredInstancesHoldOneCharacter) {
    std::string list;
    for (int i = 0; i < 100; ++i)
        list += std::string(i ? ", " : "") + "{\"model\": " + jsonQuoted(modelFrom("", 1)) + ", \"position\": [" +
                std::to_string(i % 10) + ", 0, " + std::to_string(i / 10) + "]}";
    AssetCache cache;
    const Scene s = loadScene(write("hundred.scene", "{\"instances\": [" + list + "]}"), cache);
    ASSERT_EQ(s.size(), 100);
    EXPECT_EQ(cache.loads(), 1);
    // The cache and the 100 instances: 101 owners of the one character.
    EXPECT_EQ(s.instances[0].characterPtr().use_count(), 101);
    EXPECT_EQ(s.instances[99].placement.position, Vec3(9, 0, 9));
}

TEST_F(SceneFiles, BuiltInNamesAndFilesBesideTheScene) {
    // "humanoid" is the built-in unless the scene's folder has a model of that name.
    AssetCache cache;
    Scene s = loadScene(write("builtin.scene", R"({"instances": [{"model": "humanoid"}, {"model": "humanoid"}]})"), cache);
    EXPECT_EQ(s.instances[0].character().name, "humanoid");
    EXPECT_EQ(s.instances[0].characterPtr(), s.instances[1].characterPtr());
    EXPECT_EQ(s.instances[0].source.model, "humanoid");
    fs::create_symlink(courseModel(1) + ".skel", dir_ / "humanoid.skel");
    fs::create_symlink(courseModel(1) + ".obj", dir_ / "humanoid.obj");
    fs::create_symlink(courseModel(1) + ".attach", dir_ / "humanoid.attach");
    AssetCache fresh;
    s = loadScene(path("builtin.scene"), fresh);
    EXPECT_EQ(s.instances[0].character().mesh.vertexCount(), loadCourseModel(1)->mesh.vertexCount());
}

TEST_F(SceneFiles, PathsAreRelativeToTheSceneFile) {
    write("scenes/poses/bend.pose", "0 0 0\n0 0 0\n0 0 0\n0.5 0 0\n");
    const std::string scene = write("scenes/one.scene", "{\"instances\": [{\"model\": " + jsonQuoted(modelFrom("scenes", 1)) +
                                                            ", \"pose\": \"poses/bend.pose\", \"method\": \"dqs\", "
                                                            "\"position\": [1, 2, 3], \"rotation\": [0, 90, 0], "
                                                            "\"scale\": 2, \"color\": [1, 0, 0], \"visible\": false}]}");
    AssetCache cache;
    const Scene s = loadScene(scene, cache);  // from another working directory than the scene's
    const Instance& i = s.instances[0];
    const Pose expected = readPose(path("scenes/poses/bend.pose"), i.character().skeleton);
    for (int j = 0; j < i.pose().size(); ++j) EXPECT_TRUE(i.pose()[j].rotation.isApprox(expected[j].rotation)) << j;
    EXPECT_FALSE(isRestPose(i.character().skeleton, i.pose()));
    EXPECT_STREQ(i.method->id, "dqs");
    EXPECT_FALSE(i.visible);
    EXPECT_EQ(i.color, Vec3(1, 0, 0));
    EXPECT_EQ(i.placement.position, Vec3(1, 2, 3));
    EXPECT_EQ(i.placement.scale, Vec3::Constant(2));
    // Rotation in degrees: 90 about Y turns +X to -Z.
    EXPECT_TRUE((i.worldMatrix().linear() * Vec3::UnitX()).isApprox(Vec3(0, 0, -2), 1e-5f));
    EXPECT_EQ(i.source.pose, path("scenes/poses/bend.pose"));
}

TEST_F(SceneFiles, RotationIsZYXInDegrees) {
    AssetCache cache;
    const Scene s = loadScene(write("r.scene", R"({"instances": [{"model": "humanoid", "rotation": [90, 90, 0]}]})"), cache);
    // R = Rz * Ry * Rx: X first. Rx(90) takes +Y to +Z, then Ry(90) takes +Z to +X.
    EXPECT_TRUE((s.instances[0].worldMatrix().linear() * Vec3::UnitY()).isApprox(Vec3::UnitX(), 1e-5f));
}

TEST_F(SceneFiles, AMissingModelNamesTheInstance) {
    const std::string scene = write("missing.scene", "{\"instances\": [{\"model\": \"humanoid\"}, {\"model\": \"nowhere/Model9\"}]}");
    AssetCache cache;
    expectInputError([&] { loadScene(scene, cache); }, 0, scene + ": /instances/1 (model \"nowhere/Model9\"): no model");
    expectInputError([&] { loadScene(scene, cache); }, 0, "Model9");
}

TEST_F(SceneFiles, ErrorsInFilesItNamesGiveTheirLine) {
    write("broken.pose", "0 0 0\n0 zero 0\n");
    const std::string scene = write("pose.scene", R"({"instances": [{"model": "humanoid", "pose": "broken.pose"}]})");
    AssetCache cache;
    expectInputError([&] { loadScene(scene, cache); }, 0, "pose.scene: /instances/0/pose: ");
    expectInputError([&] { loadScene(scene, cache); }, 0, "broken.pose:2:");

    write("bad/Model1.skel", "0 0 0 -1\n1 0 0 7\n");
    const std::string skel = write("skel.scene", R"({"instances": [{"model": "bad/Model1"}]})");
    expectInputError([&] { loadScene(skel, cache); }, 0, "/instances/0 (model \"bad/Model1\"): ");
    expectInputError([&] { loadScene(skel, cache); }, 0, "Model1.skel:2:");

    const std::string texture = write("texture.scene", R"({"instances": [{"model": "humanoid", "texture": "none.png"}]})");
    expectInputError([&] { loadScene(texture, cache); }, 0, "/instances/0/texture: no image file");

    const std::string anim = write("anim.scene", R"({"instances": [{"model": "humanoid", "anim": "walk.nothing"}]})");
    expectInputError([&] { loadScene(anim, cache); }, 0, "/instances/0/anim: ");
    // A syntax error in the scene file itself: its line.
    const std::string syntax = write("syntax.scene", "{\n\"instances\": [\n}\n");
    expectInputError([&] { loadScene(syntax, cache); }, 3, "syntax.scene:3: not valid JSON");
}

TEST_F(SceneFiles, ASavedSceneLoadsAsTheSameScene) {
    write("in/wave.pose", "0 0 0\n0 0 0\n0 0 0\n0.4 0 0\n");
    const std::string original =
        write("in/four.scene",
              "{\"reflection\": true, \"camera\": {\"yaw\": 30, \"distance\": 5}, \"light\": {\"direction\": [1, -1, 0]},"
              " \"instances\": [{\"model\": " + jsonQuoted(modelFrom("in", 1)) + ", \"pose\": \"wave.pose\"}, {\"model\": " +
                  jsonQuoted(modelFrom("in", 2)) + ", \"position\": [1, 0, 0]}, {\"model\": \"humanoid\"}]}");
    AssetCache cache;
    Scene s = loadScene(original, cache);
    // Edit: a pose by hand, a rename, a hidden instance, a color, a method.
    s.instances[1].setJointTransform(2, 0.3f, -0.2f, 0.1f);
    s.instances[1].name = "second one";
    s.instances[2].visible = false;
    s.instances[2].color = Vec3(0.2f, 0.4f, 0.6f);
    s.instances[2].method = &method("dqs");
    s.instances[2].placement.rotationDegrees = Vec3(0, 45, 0);

    const std::string saved = path("out/saved.scene");
    fs::create_directories(dir_ / "out");
    const std::vector<InstanceSource> sources = saveScene(saved, s);
    ASSERT_EQ(sources.size(), 3u);
    // The untouched pose keeps its file; the edited one has a new one beside the scene.
    EXPECT_EQ(sources[0].pose, path("in/wave.pose"));
    EXPECT_EQ(sources[1].pose, path("out/saved.second_one.pose"));
    EXPECT_TRUE(fs::exists(dir_ / "out/saved.second_one.pose"));
    const std::string text = readTextFile(saved);
    EXPECT_NE(text.find("\"pose\": \"../in/wave.pose\""), std::string::npos) << text;
    EXPECT_NE(text.find("\"model\": \"humanoid\""), std::string::npos) << text;
    EXPECT_NE(text.find("\"model\": \"" + modelFrom("out", 1) + "\""), std::string::npos) << text;

    AssetCache again;
    const Scene back = loadScene(saved, again);
    EXPECT_EQ(back.settings, s.settings);
    ASSERT_EQ(back.size(), s.size());
    for (int k = 0; k < s.size(); ++k) {
        SCOPED_TRACE(k);
        const Instance &a = s.instances[k], &b = back.instances[k];
        EXPECT_EQ(b.name, a.name);
        EXPECT_EQ(b.character().name, a.character().name);
        EXPECT_EQ(b.placement.position, a.placement.position);
        EXPECT_EQ(b.placement.rotationDegrees, a.placement.rotationDegrees);
        EXPECT_EQ(b.placement.scale, a.placement.scale);
        EXPECT_EQ(b.method, a.method);
        EXPECT_EQ(b.visible, a.visible);
        EXPECT_EQ(b.color, a.color);
        ASSERT_EQ(b.pose().size(), a.pose().size());
        for (int j = 0; j < a.pose().size(); ++j)
            EXPECT_NEAR(std::abs(b.pose()[j].rotation.dot(a.pose()[j].rotation)), 1.0f, 1e-6f) << "joint " << j;
    }
}

TEST_F(SceneFiles, SideBySideSpacesModelsByTheirBounds) {
    Scene s;
    for (int n = 1; n <= 4; ++n) s.instances.emplace_back(loadCourseModel(n));
    s.instances[2].placement.position = Vec3(5, 5, 5);  // where it was does not matter
    arrangeSideBySide(s);
    std::vector<Bounds> b;
    for (const Instance& i : s.instances) b.push_back(restBounds(i));
    for (int k = 0; k + 1 < 4; ++k) {
        EXPECT_LT(b[k].max.x(), b[k + 1].min.x()) << "instance " << k << " overlaps the next";
        EXPECT_NEAR(b[k].min.y(), b[k + 1].min.y(), 1e-5f) << "they stand on one floor";
        EXPECT_NEAR(b[k].center().z(), 0.0f, 1e-5f);
    }
    EXPECT_NEAR(b.front().min.x(), -b.back().max.x(), 1e-4f);  // the row is centered
    const Bounds all = sceneRestBounds(s);
    EXPECT_NEAR(all.center().x(), 0.0f, 1e-4f);
}

// An instance's "anim" in .keys form is read for its character, as `--anim` reads it: the
// lines turn on top of the rest rotation. A model with a rest rotation (a glTF joint's) shows
// the difference: read alone, the keys would replace the rest rotation instead.
TEST_F(SceneFiles, KeysPlayOnTopOfTheInstancesRestPose) {
    Character turned = *loadCharacter(AssetSpec::fromArgument("humanoid"));
    std::vector<Joint> joints = turned.skeleton.joints();
    joints[1].rest.rotation = Quat(Eigen::AngleAxisf(0.7f, Vec3::UnitX()));
    turned.skeleton = Skeleton::fromJoints(joints);
    Asset asset;
    asset.characters.push_back(std::make_shared<Character>(turned));
    writeGltf(asset, path("turned.glb"), {});
    write("bend.keys", "key 0\n0 0 0\n0 0 0.5\nkey 1\n0 0 0\n0 0 0.5\n");
    write("s.scene", R"({"instances": [{"model": "turned.glb", "anim": "bend.keys"}]})");
    AssetCache cache;
    Scene scene = loadScene(path("s.scene"), cache);
    ScenePlayer().apply(scene, 0.5f);
    const Instance& instance = scene.instances[0];
    Pose expected = Pose::rest(instance.character().skeleton);
    setJointEuler(instance.character().skeleton, expected, 1, Vec3(0, 0, 0.5f));
    EXPECT_TRUE(instance.pose().local[1].rotation.isApprox(expected.local[1].rotation, 1e-5f))
        << "the keys did not turn on top of the rest rotation";
    EXPECT_TRUE(jointEuler(instance.character().skeleton, instance.pose(), 1).isApprox(Vec3(0, 0, 0.5f), 1e-4f));
}
