// Scene files as text: every key of the format read and written back the same, and every
// bad scene refused with the JSON pointer (or, for syntax, the line) of what is wrong.
#include "core/io/scene/scene_file.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

using namespace marionette;

namespace {

// The issue's example.
const char* const kExample = R"({ "floor": true, "shadows": true,
  "camera": {"yaw": 20, "pitch": 10, "distance": 4, "target": [0, 0.8, 0]},
  "light": {"direction": [-0.4, -1, -0.3]},
  "instances": [
    {"model": "data/course/Model1", "position": [-0.7, 0, 0]},
    {"model": "data/course/Model2", "position": [0.7, 0, 0], "rotation": [0, 30, 0],
     "pose": "wave.pose", "method": "dqs", "visible": true} ] }
)";

// A scene that sets every key to something other than its default.
SceneFile everyKey() {
    SceneFile s;
    s.settings.floor = false;
    s.settings.shadows = false;
    s.settings.reflection = true;
    s.settings.camera = {12.5f, -30.0f, 3.25f, Vec3(0.1f, 0.8f, -0.2f)};
    s.settings.lightDirection = Vec3(0.3f, -1.0f, 0.7f);
    SceneFileInstance a;
    a.model = "models/Model1";
    a.name = "left \"one\"";
    a.placement.position = Vec3(-0.7f, 0.01f, 1e-7f);
    a.placement.rotationDegrees = Vec3(10, 30.5f, -45);
    a.placement.scale = Vec3::Constant(1.25f);
    a.pose = "poses/wave.pose";
    a.method = "dqs";
    a.color = Vec3(0.9f, 0.1f, 0.333f);
    a.texture = "skin.png";
    a.visible = false;
    SceneFileInstance b;
    b.model = "humanoid";
    b.placement.scale = Vec3(1, 2, -1);
    b.anim = "walk.keys";
    b.clip = "walk";
    b.timeOffset = -0.5f;
    b.loop = true;
    s.instances = {a, b};
    return s;
}

// Expects `text` to be refused with a message that has `pointer` and `needle`, at `line`
// (0: no line, the JSON pointer says where).
void expectRefused(const std::string& text, int line, const std::string& pointer, const std::string& needle) {
    SCOPED_TRACE(text);
    expectInputError([&] { parseSceneFile(text, "bad.scene"); }, line, "bad.scene" + std::string(line ? ":" : ": ") +
                                                                           (line ? std::to_string(line) + ": " : "") + pointer);
    expectInputError([&] { parseSceneFile(text, "bad.scene"); }, line, needle);
}

}  // namespace

TEST(SceneFile, ReadsTheIssuesExample) {
    const SceneFile s = parseSceneFile(kExample, "example.scene");
    EXPECT_TRUE(s.settings.floor);
    EXPECT_TRUE(s.settings.shadows);
    EXPECT_FALSE(s.settings.reflection);  // off unless asked for
    EXPECT_EQ(s.settings.camera.yawDegrees, 20.0f);
    EXPECT_EQ(s.settings.camera.pitchDegrees, 10.0f);
    EXPECT_EQ(s.settings.camera.distance, 4.0f);
    EXPECT_EQ(s.settings.camera.target, Vec3(0, 0.8f, 0));
    EXPECT_EQ(s.settings.lightDirection, Vec3(-0.4f, -1, -0.3f));
    ASSERT_EQ(s.instances.size(), 2u);
    EXPECT_EQ(s.instances[0].model, "data/course/Model1");
    EXPECT_EQ(s.instances[0].placement.position, Vec3(-0.7f, 0, 0));
    EXPECT_EQ(s.instances[0].placement.scale, Vec3::Ones());
    EXPECT_EQ(s.instances[1].placement.rotationDegrees, Vec3(0, 30, 0));
    EXPECT_EQ(s.instances[1].pose, "wave.pose");
    EXPECT_EQ(s.instances[1].method, "dqs");
    EXPECT_TRUE(s.instances[1].visible);
}

TEST(SceneFile, DefaultsForWhatIsLeftOut) {
    const SceneFile s = parseSceneFile(R"({"instances": [{"model": "humanoid"}]})", "min.scene");
    EXPECT_EQ(s.settings, SceneSettings{});
    EXPECT_TRUE(s.settings.floor);
    EXPECT_TRUE(s.settings.shadows);  // shadows on by default
    EXPECT_FALSE(s.settings.reflection);
    EXPECT_TRUE(s.settings.camera.empty());
    SceneFileInstance expected;
    expected.model = "humanoid";
    EXPECT_EQ(s.instances[0], expected);
    EXPECT_TRUE(parseSceneFile(R"({"instances": []})", "empty.scene").instances.empty());
}

TEST(SceneFile, UniformScaleIsANumber) {
    const SceneFile s = parseSceneFile(R"({"instances": [{"model": "m", "scale": 2}, {"model": "m", "scale": [1, 2, 3]}]})", "s");
    EXPECT_EQ(s.instances[0].placement.scale, Vec3::Constant(2));
    EXPECT_EQ(s.instances[1].placement.scale, Vec3(1, 2, 3));
    const std::string text = formatSceneFile(s);
    EXPECT_NE(text.find("\"scale\": 2"), std::string::npos) << text;
    EXPECT_NE(text.find("\"scale\": [1, 2, 3]"), std::string::npos) << text;
}

TEST(SceneFile, EveryKeyRoundTrips) {
    const SceneFile s = everyKey();
    const std::string text = formatSceneFile(s);
    EXPECT_EQ(parseSceneFile(text, "written.scene"), s) << text;
    // Written again, the same text: nothing drifts.
    EXPECT_EQ(formatSceneFile(parseSceneFile(text, "written.scene")), text);
    for (const char* key : {"\"floor\"", "\"shadows\"", "\"reflection\"", "\"camera\"", "\"yaw\"", "\"pitch\"",
                            "\"distance\"", "\"target\"", "\"light\"", "\"direction\"", "\"instances\"", "\"model\"",
                            "\"name\"", "\"position\"", "\"rotation\"", "\"scale\"", "\"pose\"", "\"anim\"", "\"clip\"",
                            "\"time_offset\"", "\"loop\"", "\"method\"", "\"color\"", "\"texture\"", "\"visible\""})
        EXPECT_NE(text.find(key), std::string::npos) << key << " missing from\n" << text;
}

TEST(SceneFile, NumbersAreWrittenShortAndReadBackExactly) {
    SceneFile s;
    SceneFileInstance i;
    i.model = "m";
    i.placement.position = Vec3(0.7f, 1.0f / 3.0f, -1e-20f);
    s.instances = {i};
    const std::string text = formatSceneFile(s);
    EXPECT_NE(text.find("[0.7, 0.33333334, -1e-20]"), std::string::npos) << text;
    EXPECT_EQ(parseSceneFile(text, "s").instances[0].placement.position, i.placement.position);
}

TEST(SceneFile, ShortValuesStayOnOneLine) {
    const std::string text = formatSceneFile(parseSceneFile(kExample, "example.scene"));
    EXPECT_NE(text.find("\n  \"camera\": {\"yaw\": 20, \"pitch\": 10, \"distance\": 4, \"target\": [0, 0.8, 0]},\n"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("\n    {\"model\": \"data/course/Model1\", \"position\": [-0.7, 0, 0]},\n"), std::string::npos)
        << text;
}

TEST(SceneFile, SyntaxErrorsNameTheLine) {
    expectRefused("{\n  \"instances\": [\n    {\"model\": \"m\",}\n  ]\n}\n", 3, "", "not valid JSON");
    expectRefused("{\"instances\": []", 1, "", "not valid JSON");
    expectRefused("{\"instances\": []}\n\n{}", 3, "", "not valid JSON");
    expectRefused("{\"instances\": [], \"floor\": tru}", 1, "", "not valid JSON");
    expectRefused("{\"instances\": [{\"model\": \"\xff\"}]}", 1, "", "not valid JSON");
    expectRefused("", 0, "", "the file is empty");
    expectRefused("  \n", 0, "", "the file is empty");
}

TEST(SceneFile, BadValuesNameTheirJsonPointer) {
    struct Case {
        const char* text;
        const char* pointer;
        const char* needle;
    };
    const Case cases[] = {
        {"[]", "/:", "expected an object"},
        {"{}", "/instances:", "missing"},
        {R"({"instances": {}})", "/instances:", "expected an array"},
        {R"({"instances": [], "colour": 1})", "/colour:", "unknown key \"colour\""},
        {R"({"instances": [{"model": "m", "positon": [0, 0, 0]}]})", "/instances/0/positon:", "did you mean \"position\""},
        {R"({"instances": [{"model": "m"}, {"model": "m", "a/b~": 1}]})", "/instances/1/a~1b~0:", "unknown key"},
        {R"({"instances": [], "camera": {"zoom": 2}})", "/camera/zoom:", "unknown key"},
        {R"({"instances": [], "light": {"dir": [0, -1, 0]}})", "/light/dir:", "did you mean \"direction\""},
        {R"({"instances": [], "floor": true, "floor": false})", "/floor:", "given twice"},
        {R"({"instances": [{"model": "m", "pose": "a", "pose": "b"}]})", "/instances/0/pose:", "given twice"},
        {R"({"instances": [{"name": "x"}]})", "/instances/0/model:", "missing"},
        {R"({"instances": [{"model": 3}]})", "/instances/0/model:", "expected a string"},
        {R"({"instances": [{"model": ""}]})", "/instances/0/model:", "is empty"},
        {R"({"instances": [7]})", "/instances/0:", "expected an object"},
        {R"({"instances": [{"model": "m", "position": [1, 2]}]})", "/instances/0/position:", "expected [x, y, z]"},
        {R"({"instances": [{"model": "m", "position": [1, "2", 3]}]})", "/instances/0/position/1:", "expected a number"},
        {R"({"instances": [{"model": "m", "position": [1, 2, 1e39]}]})", "/instances/0/position/2:", "out of range"},
        {R"({"instances": [{"model": "m", "position": [1, 2, 1e400]}]})", "/instances/0/position/2:", "out of range"},
        {R"({"instances": [], "light": {"direction": [0, -1e400, 0]}})", "/light/direction/1:", "out of range"},
        {R"({"instances": [{"model": "m", "scale": -1e400}]})", "/instances/0/scale:", "out of range"},
        {R"({"instances": [{"model": "m", "rotation": 30}]})", "/instances/0/rotation:", "expected [x, y, z]"},
        {R"({"instances": [{"model": "m", "scale": 0}]})", "/instances/0/scale:", "zero"},
        {R"({"instances": [{"model": "m", "scale": [1, 0, 1]}]})", "/instances/0/scale:", "zero"},
        {R"({"instances": [{"model": "m", "scale": "big"}]})", "/instances/0/scale:", "a number or [x, y, z]"},
        {R"({"instances": [{"model": "m", "pose": "p", "anim": "a"}]})", "/instances/0/anim:", "not both"},
        {R"({"instances": [{"model": "m", "clip": "walk"}]})", "/instances/0/clip:", "there is none"},
        {R"({"instances": [{"model": "m", "time_offset": 1}]})", "/instances/0/time_offset:", "there is none"},
        {R"({"instances": [{"model": "m", "loop": true}]})", "/instances/0/loop:", "there is none"},
        {R"({"instances": [{"model": "m", "anim": "a", "time_offset": "soon"}]})", "/instances/0/time_offset:", "expected a number"},
        {R"({"instances": [{"model": "m", "method": "cheap"}]})", "/instances/0/method:", "the methods are lbs, dqs"},
        {R"({"instances": [{"model": "m", "color": [255, 0, 0]}]})", "/instances/0/color:", "0..1"},
        {R"({"instances": [{"model": "m", "color": [1, -0.1, 0]}]})", "/instances/0/color:", "0..1"},
        {R"({"instances": [{"model": "m", "texture": ""}]})", "/instances/0/texture:", "is empty"},
        {R"({"instances": [{"model": "m", "visible": "yes"}]})", "/instances/0/visible:", "expected true or false"},
        {R"({"instances": [{"model": "m", "visible": 1}]})", "/instances/0/visible:", "expected true or false"},
        {R"({"instances": [], "shadows": null})", "/shadows:", "found null"},
        {R"({"instances": [], "reflection": "on"})", "/reflection:", "expected true or false"},
        {R"({"instances": [], "camera": {"distance": 0}})", "/camera/distance:", "positive"},
        {R"({"instances": [], "camera": {"pitch": 95}})", "/camera/pitch:", "-90..90"},
        {R"({"instances": [], "camera": {"target": [0, 1]}})", "/camera/target:", "expected [x, y, z]"},
        {R"({"instances": [], "camera": [20, 10]})", "/camera:", "expected an object"},
        {R"({"instances": [], "light": {"direction": [0, 0, 0]}})", "/light/direction:", "zero"},
        {R"({"instances": [], "light": {"direction": [0, 0, -1e-30]}})", "/light/direction:", "zero"},
        {R"({"instances": [], "light": [0, -1, 0]})", "/light:", "expected an object"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.text);
        expectInputError([&] { parseSceneFile(c.text, "bad.scene"); }, 0, std::string("bad.scene: ") + c.pointer);
        expectInputError([&] { parseSceneFile(c.text, "bad.scene"); }, 0, c.needle);
    }
}

TEST(SceneFile, DeepNestingIsRefusedNotRecursedInto) {
    const std::string deep = "{\"instances\": [], \"camera\": " + std::string(10000, '[') + std::string(10000, ']') + "}";
    expectInputError([&] { parseSceneFile(deep, "deep.scene"); }, 0, "nested deeper than");
}

TEST(SceneFile, WritesAtomicallyAndReadsBack) {
    const std::string path = testing::TempDir() + "/scene_file_write_test.scene";
    writeSceneFile(path, everyKey());
    EXPECT_EQ(readSceneFile(path), everyKey());
    std::remove(path.c_str());
    expectInputError([&] { readSceneFile(path); }, 0, "scene_file_write_test.scene");
    EXPECT_THROW(writeSceneFile("/nonexistent-dir/x.scene", everyKey()), std::runtime_error);
}
