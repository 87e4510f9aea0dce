// Writing scene files: a small JSON printer that keeps short values on one line
// ("position": [0.7, 0, 0]) and indents the rest, so the files read and diff well.
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/io/atomic_file.hpp"
#include "core/io/number_format.hpp"
#include "core/io/scene/scene_file.hpp"

namespace marionette {

namespace {

// A value to print: a scalar already in JSON text, or an object or array of values.
struct Value {
    enum Kind { Scalar, Object, Array } kind = Scalar;
    std::string text;                                   // Scalar
    std::vector<std::pair<std::string, Value>> members;  // Object
    std::vector<Value> items;                           // Array

    static Value object() { return {Object, {}, {}, {}}; }
    static Value array() { return {Array, {}, {}, {}}; }
    Value& add(const std::string& key, Value v) { return members.emplace_back(key, std::move(v)).second; }
};

Value jsonString(const std::string& s) {
    try {
        return {Value::Scalar, nlohmann::json(s).dump(), {}, {}};
    } catch (const nlohmann::json::type_error&) {
        throw std::runtime_error("scene file: " + s + ": cannot be written in JSON (not UTF-8)");
    }
}
Value jsonNumber(float x) { return {Value::Scalar, shortest(x), {}, {}}; }
Value jsonBool(bool b) { return {Value::Scalar, b ? "true" : "false", {}, {}}; }
Value jsonVec3(const Vec3& v) {
    Value a = Value::array();
    for (int k = 0; k < 3; ++k) a.items.push_back(jsonNumber(v[k]));
    return a;
}

std::string oneLine(const Value& v) {
    if (v.kind == Value::Scalar) return v.text;
    std::string s(1, v.kind == Value::Object ? '{' : '[');
    const std::size_t n = v.kind == Value::Object ? v.members.size() : v.items.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (i) s += ", ";
        if (v.kind == Value::Object) s += jsonString(v.members[i].first).text + ": " + oneLine(v.members[i].second);
        else s += oneLine(v.items[i]);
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
    const std::size_t n = v.kind == Value::Object ? v.members.size() : v.items.size();
    for (std::size_t i = 0; i < n; ++i) {
        out += inner;
        if (v.kind == Value::Object) {
            const std::string key = jsonString(v.members[i].first).text + ": ";
            out += key;
            print(v.members[i].second, indent + 2, inner.size() + key.size(), out);
        } else {
            print(v.items[i], indent + 2, inner.size(), out);
        }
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
    for (const SceneFileInstance& i : scene.instances) instances.items.push_back(instanceValue(i));

    // The instances always one a line (or more): a scene reads as its list.
    std::string out = "{\n";
    for (std::size_t m = 0; m < root.members.size(); ++m) {
        const auto& [key, value] = root.members[m];
        const std::string prefix = "  " + jsonString(key).text + ": ";
        out += prefix;
        if (key == "instances" && !value.items.empty()) {
            out += "[\n";
            for (std::size_t i = 0; i < value.items.size(); ++i) {
                out += "    ";
                print(value.items[i], 4, 4, out);
                out += i + 1 < value.items.size() ? ",\n" : "\n";
            }
            out += "  ]";
        } else {
            print(value, 2, prefix.size(), out);
        }
        out += m + 1 < root.members.size() ? ",\n" : "\n";
    }
    return out + "}\n";
}

void writeSceneFile(const std::string& path, const SceneFile& scene) {
    writeFileAtomically(path, formatSceneFile(scene));
}

}  // namespace marionette
