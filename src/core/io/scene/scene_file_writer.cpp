// Writing scene files: a small JSON printer that keeps short values on one line
// ("position": [0.7, 0, 0]) and indents the rest, so the files read and diff well.
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/io/atomic_file.hpp"
#include "core/io/number_format.hpp"
#include "core/io/scene/scene_file.hpp"

namespace marionette {

namespace {

// A value to print: a scalar already in JSON text, or an object (keys with values) or an
// array (values) of values. Keys and values apart: a value holding pairs of itself is not
// allowed while it is incomplete.
struct Value {
    enum Kind { Scalar, Object, Array };
    Kind kind = Scalar;
    std::string text;               // Scalar
    std::vector<std::string> keys;  // Object: one per child
    std::vector<Value> children;    // Object, Array

    static Value scalar(std::string text) {
        Value v;
        v.text = std::move(text);
        return v;
    }
    static Value object() {
        Value v;
        v.kind = Object;
        return v;
    }
    static Value array() {
        Value v;
        v.kind = Array;
        return v;
    }
    Value& add(const std::string& key, Value v) {
        keys.push_back(key);
        children.push_back(std::move(v));
        return children.back();
    }
};

Value jsonString(const std::string& s) {
    try {
        return Value::scalar(nlohmann::json(s).dump());
    } catch (const nlohmann::json::type_error&) {
        throw std::runtime_error("scene file: " + s + ": cannot be written in JSON (not UTF-8)");
    }
}
Value jsonNumber(float x) { return Value::scalar(shortest(x)); }
Value jsonBool(bool b) { return Value::scalar(b ? "true" : "false"); }
Value jsonVec3(const Vec3& v) {
    Value a = Value::array();
    for (int k = 0; k < 3; ++k) a.children.push_back(jsonNumber(v[k]));
    return a;
}

std::string oneLine(const Value& v) {
    if (v.kind == Value::Scalar) return v.text;
    std::string s(1, v.kind == Value::Object ? '{' : '[');
    for (std::size_t i = 0; i < v.children.size(); ++i) {
        if (i) s += ", ";
        if (v.kind == Value::Object) s += jsonString(v.keys[i]).text + ": ";
        s += oneLine(v.children[i]);
    }
    return s + (v.kind == Value::Object ? '}' : ']');
}

// Prints v, which starts `column` characters into its line: on that line when it fits in
// kWidth, else one member or item a line, indented by `indent` + 2.
constexpr std::size_t kWidth = 100;
void print(const Value& v, std::size_t indent, std::size_t column, std::string& out) {
    const std::string line = oneLine(v);
    if (v.kind == Value::Scalar || column + line.size() <= kWidth) {
        out += line;
        return;
    }
    const std::string inner(indent + 2, ' ');
    out += v.kind == Value::Object ? "{\n" : "[\n";
    const std::size_t n = v.children.size();
    for (std::size_t i = 0; i < n; ++i) {
        out += inner;
        const std::string key = v.kind == Value::Object ? jsonString(v.keys[i]).text + ": " : "";
        out += key;
        print(v.children[i], indent + 2, inner.size() + key.size(), out);
        out += i + 1 < n ? ",\n" : "\n";
    }
    out += std::string(indent, ' ') + (v.kind == Value::Object ? '}' : ']');
}

Value instanceValue(const SceneFileInstance& i) {
    Value v = Value::object();
    v.add("model", jsonString(i.model));
    if (!i.name.empty()) v.add("name", jsonString(i.name));
    const Placement& p = i.placement;
    if (!p.position.isZero(0)) v.add("position", jsonVec3(p.position));
    if (!p.rotationDegrees.isZero(0)) v.add("rotation", jsonVec3(p.rotationDegrees));
    if (p.scale != Vec3::Ones()) {
        const bool uniform = p.scale.x() == p.scale.y() && p.scale.y() == p.scale.z();
        v.add("scale", uniform ? jsonNumber(p.scale.x()) : jsonVec3(p.scale));
    }
    if (!i.pose.empty()) v.add("pose", jsonString(i.pose));
    if (!i.anim.empty()) {
        v.add("anim", jsonString(i.anim));
        if (!i.clip.empty()) v.add("clip", jsonString(i.clip));
        if (i.timeOffset != 0.0f) v.add("time_offset", jsonNumber(i.timeOffset));
        if (i.loop) v.add("loop", jsonBool(true));
    }
    if (!i.method.empty()) v.add("method", jsonString(i.method));
    if (i.color) v.add("color", jsonVec3(*i.color));
    if (!i.texture.empty()) v.add("texture", jsonString(i.texture));
    if (!i.visible) v.add("visible", jsonBool(false));
    return v;
}

}  // namespace

std::string formatSceneFile(const SceneFile& scene) {
    const SceneSettings& s = scene.settings;
    Value root = Value::object();
    root.add("floor", jsonBool(s.floor));
    root.add("shadows", jsonBool(s.shadows));
    root.add("reflection", jsonBool(s.reflection));
    if (!s.camera.empty()) {
        Value& camera = root.add("camera", Value::object());
        if (s.camera.yawDegrees) camera.add("yaw", jsonNumber(*s.camera.yawDegrees));
        if (s.camera.pitchDegrees) camera.add("pitch", jsonNumber(*s.camera.pitchDegrees));
        if (s.camera.distance) camera.add("distance", jsonNumber(*s.camera.distance));
        if (s.camera.target) camera.add("target", jsonVec3(*s.camera.target));
    }
    root.add("light", Value::object()).add("direction", jsonVec3(s.lightDirection));
    Value& instances = root.add("instances", Value::array());
    for (const SceneFileInstance& i : scene.instances) instances.children.push_back(instanceValue(i));

    // The instances always one a line (or more): a scene reads as its list.
    std::string out = "{\n";
    for (std::size_t m = 0; m < root.children.size(); ++m) {
        const std::string& key = root.keys[m];
        const Value& value = root.children[m];
        const std::string prefix = "  " + jsonString(key).text + ": ";
        out += prefix;
        if (key == "instances" && !value.children.empty()) {
            out += "[\n";
            for (std::size_t i = 0; i < value.children.size(); ++i) {
                out += "    ";
                print(value.children[i], 4, 4, out);
                out += i + 1 < value.children.size() ? ",\n" : "\n";
            }
            out += "  ]";
        } else {
            print(value, 2, prefix.size(), out);
        }
        out += m + 1 < root.children.size() ? ",\n" : "\n";
    }
    return out + "}\n";
}

void writeSceneFile(const std::string& path, const SceneFile& scene) {
    writeFileAtomically(path, formatSceneFile(scene));
}

}  // namespace marionette
