// Reading scene files: JSON syntax through nlohmann-json, then every value checked where
// it stands, so each error names its JSON pointer.
#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <span>

#include "core/error.hpp"
#include "core/io/scene/scene_file.hpp"
#include "core/io/text_scanner.hpp"
#include "core/skinning/skinning_method.hpp"

namespace marionette {

namespace {

using Json = nlohmann::json;

// Deeper than any scene needs, shallow enough that no input can exhaust the stack.
constexpr int kMaxDepth = 32;

const char* const kSceneKeys[] = {"floor", "shadows", "reflection", "camera", "light", "instances"};
const char* const kCameraKeys[] = {"yaw", "pitch", "distance", "target"};
const char* const kLightKeys[] = {"direction"};
const char* const kInstanceKeys[] = {"model", "name",   "position", "rotation", "scale",   "pose",   "anim",
                                     "clip",  "time_offset", "loop", "method",  "color", "texture", "visible"};

// A key as a JSON pointer's reference token (RFC 6901): ~ is ~0, / is ~1.
std::string pointerToken(std::string_view key) {
    std::string out;
    for (char c : key) {
        if (c == '~') out += "~0";
        else if (c == '/') out += "~1";
        else out += c;
    }
    return out;
}

// For "did you mean": the edit distance between two short keys.
int editDistance(std::string_view a, std::string_view b) {
    std::vector<int> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = int(j);
    for (std::size_t i = 1; i <= a.size(); ++i) {
        int diagonal = row[0];
        row[0] = int(i);
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const int above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

// For messages: a key or string value, cut short when it is huge.
std::string quotedText(std::string_view s) {
    constexpr std::size_t kMax = 40;
    return "\"" + std::string(s.substr(0, kMax)) + (s.size() > kMax ? "...\"" : "\"");
}

class SceneReader {
public:
    explicit SceneReader(std::string source) : source_(std::move(source)) {}

    [[noreturn]] void fail(const std::string& pointer, const std::string& what) const {
        throw InputError(source_, 0, (pointer.empty() ? "/" : pointer) + ": " + what);
    }

    // The object at `pointer`, with no key outside `allowed`.
    const Json& object(const Json& value, const std::string& pointer, std::span<const char* const> allowed) const {
        if (!value.is_object()) fail(pointer, "expected an object {...}, found " + typeName(value));
        for (const auto& [key, member] : value.items()) {
            if (std::find(allowed.begin(), allowed.end(), std::string_view(key)) != allowed.end()) continue;
            std::string known, suggestion;
            int best = 3;  // suggest only close matches: a typo or a shortening, not another word
            for (const char* k : allowed) {
                known += std::string(known.empty() ? "" : ", ") + k;
                const bool shortened = key.size() >= 2 && std::string_view(k).starts_with(key);
                const int d = shortened ? 0 : editDistance(key, k);
                if (d < best) best = d, suggestion = k;
            }
            fail(pointer + "/" + pointerToken(key),
                 "unknown key " + quotedText(key) + (suggestion.empty() ? "" : " (did you mean \"" + suggestion + "\"?)") +
                     "; the keys here are " + known);
        }
        return value;
    }

    bool boolean(const Json& v, const std::string& pointer) const {
        if (!v.is_boolean()) fail(pointer, "expected true or false, found " + typeName(v));
        return v.get<bool>();
    }

    float number(const Json& v, const std::string& pointer) const {
        if (!v.is_number()) fail(pointer, "expected a number, found " + typeName(v));
        const double d = v.get<double>();
        if (!std::isfinite(d) || std::abs(d) > double(std::numeric_limits<float>::max()))
            fail(pointer, "the number is out of range");
        return float(d);
    }

    Vec3 vec3(const Json& v, const std::string& pointer) const {
        if (!v.is_array() || v.size() != 3) fail(pointer, "expected [x, y, z] (three numbers), found " + typeName(v));
        return {number(v[0], pointer + "/0"), number(v[1], pointer + "/1"), number(v[2], pointer + "/2")};
    }

    std::string string(const Json& v, const std::string& pointer, bool allowEmpty = false) const {
        if (!v.is_string()) fail(pointer, "expected a string, found " + typeName(v));
        const std::string& s = v.get_ref<const std::string&>();
        if (!allowEmpty && s.empty()) fail(pointer, "is empty");
        if (s.find('\0') != std::string::npos) fail(pointer, "holds a NUL character");
        return s;
    }

    SceneFile scene(const Json& root) const {
        object(root, "", kSceneKeys);
        SceneFile out;
        SceneSettings& s = out.settings;
        if (root.contains("floor")) s.floor = boolean(root["floor"], "/floor");
        if (root.contains("shadows")) s.shadows = boolean(root["shadows"], "/shadows");
        if (root.contains("reflection")) s.reflection = boolean(root["reflection"], "/reflection");
        if (root.contains("camera")) s.camera = camera(root["camera"], "/camera");
        if (root.contains("light")) {
            const Json& light = object(root["light"], "/light", kLightKeys);
            if (light.contains("direction")) {
                s.lightDirection = vec3(light["direction"], "/light/direction");
                if (!(s.lightDirection.norm() > 1e-12f)) fail("/light/direction", "the light's direction is zero");
            }
        }
        if (!root.contains("instances")) fail("/instances", "missing: a scene lists its \"instances\" (it may be [])");
        const Json& list = root["instances"];
        if (!list.is_array()) fail("/instances", "expected an array [...] of instances, found " + typeName(list));
        for (std::size_t i = 0; i < list.size(); ++i) out.instances.push_back(instance(list[i], "/instances/" + std::to_string(i)));
        return out;
    }

private:
    static std::string typeName(const Json& v) {
        if (v.is_array()) return "an array of " + std::to_string(v.size());
        if (v.is_object()) return "an object";
        if (v.is_string()) return "a string";
        if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
        if (v.is_number()) return "a number";
        return "null";
    }

    SceneCamera camera(const Json& v, const std::string& pointer) const {
        object(v, pointer, kCameraKeys);
        SceneCamera c;
        if (v.contains("yaw")) c.yawDegrees = number(v["yaw"], pointer + "/yaw");
        if (v.contains("pitch")) {
            c.pitchDegrees = number(v["pitch"], pointer + "/pitch");
            if (std::abs(*c.pitchDegrees) > 90.0f) fail(pointer + "/pitch", "the pitch is -90..90 degrees");
        }
        if (v.contains("distance")) {
            c.distance = number(v["distance"], pointer + "/distance");
            if (!(*c.distance > 0.0f)) fail(pointer + "/distance", "the distance must be positive");
        }
        if (v.contains("target")) c.target = vec3(v["target"], pointer + "/target");
        return c;
    }

    SceneFileInstance instance(const Json& v, const std::string& pointer) const {
        object(v, pointer, kInstanceKeys);
        SceneFileInstance out;
        if (!v.contains("model")) fail(pointer + "/model", "missing: every instance names its \"model\"");
        out.model = string(v["model"], pointer + "/model");
        if (v.contains("name")) out.name = string(v["name"], pointer + "/name", true);
        if (v.contains("position")) out.placement.position = vec3(v["position"], pointer + "/position");
        if (v.contains("rotation")) out.placement.rotationDegrees = vec3(v["rotation"], pointer + "/rotation");
        if (v.contains("scale")) {
            const Json& s = v["scale"];
            const std::string p = pointer + "/scale";
            if (s.is_number()) out.placement.scale = Vec3::Constant(number(s, p));
            else if (s.is_array()) out.placement.scale = vec3(s, p);
            else fail(p, "expected a number or [x, y, z], found " + typeName(s));
            if ((out.placement.scale.array() == 0.0f).any()) fail(p, "a scale of zero flattens the character");
        }
        if (v.contains("pose")) out.pose = string(v["pose"], pointer + "/pose");
        if (v.contains("anim")) {
            if (!out.pose.empty()) fail(pointer + "/anim", "give \"pose\" or \"anim\", not both");
            out.anim = string(v["anim"], pointer + "/anim");
        }
        for (const char* key : {"clip", "time_offset", "loop"})
            if (v.contains(key) && out.anim.empty())
                fail(pointer + "/" + key, std::string("\"") + key + "\" belongs to an \"anim\", and there is none");
        if (v.contains("clip")) out.clip = string(v["clip"], pointer + "/clip");
        if (v.contains("time_offset")) out.timeOffset = number(v["time_offset"], pointer + "/time_offset");
        if (v.contains("loop")) out.loop = boolean(v["loop"], pointer + "/loop");
        if (v.contains("method")) {
            out.method = string(v["method"], pointer + "/method");
            if (!findSkinningMethod(out.method)) {
                std::string ids;
                for (const std::string& id : skinningMethodIds()) ids += (ids.empty() ? "" : ", ") + id;
                fail(pointer + "/method", "no skinning method " + quotedText(out.method) + " (the methods are " + ids + ")");
            }
        }
        if (v.contains("color")) {
            out.color = vec3(v["color"], pointer + "/color");
            if ((out.color->array() < 0.0f).any() || (out.color->array() > 1.0f).any())
                fail(pointer + "/color", "each of r, g, b is 0..1");
        }
        if (v.contains("texture")) out.texture = string(v["texture"], pointer + "/texture");
        if (v.contains("visible")) out.visible = boolean(v["visible"], pointer + "/visible");
        return out;
    }

    std::string source_;
};

// Where the parser is: the containers open around the value being read.
class ParsePosition {
public:
    struct Frame {
        bool array;
        std::string pointer;  // of the container itself
        std::size_t index;    // arrays: the element being read
        std::string key;      // objects: the member being read
        std::set<std::string> keys;
    };
    std::vector<Frame> frames;

    // The pointer of the value being read.
    std::string pointer() const {
        if (frames.empty()) return "";
        const Frame& f = frames.back();
        return f.pointer + "/" + (f.array ? std::to_string(f.index) : pointerToken(f.key));
    }
};

// Watches the parser: refuses repeated keys (JSON allows them, nlohmann keeps the last,
// a user meant one of them) and nesting no scene needs. It keeps its position outside
// itself (nlohmann copies the callback), so an error the parser throws can say where.
class ParseWatch {
public:
    ParseWatch(const SceneReader& reader, ParsePosition& at) : reader_(reader), at_(at) {}

    bool operator()(int depth, Json::parse_event_t event, Json& parsed) {
        using E = Json::parse_event_t;
        if (depth > kMaxDepth) reader_.fail(pointer(), "nested deeper than " + std::to_string(kMaxDepth) + " levels");
        switch (event) {
            case E::object_start:
            case E::array_start:
                at_.frames.push_back({event == E::array_start, pointer(), 0, {}, {}});
                break;
            case E::key: {
                ParsePosition::Frame& f = at_.frames.back();
                f.key = parsed.get<std::string>();
                if (!f.keys.insert(f.key).second) reader_.fail(pointer(), "the key " + quotedText(f.key) + " is given twice");
                break;
            }
            case E::object_end:
            case E::array_end:
                at_.frames.pop_back();
                [[fallthrough]];
            case E::value:
                if (!at_.frames.empty() && at_.frames.back().array) ++at_.frames.back().index;
                break;
        }
        return true;
    }

private:
    std::string pointer() const { return at_.pointer(); }

    const SceneReader& reader_;
    ParsePosition& at_;
};

// nlohmann's message without its "[json.exception...] parse error at line L, column C: ".
std::string syntaxMessage(const Json::parse_error& e) {
    const std::string what = e.what();
    const std::size_t column = what.find("column ");
    const std::size_t colon = column == std::string::npos ? column : what.find(": ", column);
    return colon == std::string::npos ? what : what.substr(colon + 2);
}

}  // namespace

SceneFile parseSceneFile(std::string_view text, const std::string& source) {
    const SceneReader reader(source);
    if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) throw InputError(source, 0, "the file is empty");
    Json root;
    ParsePosition at;
    try {
        root = Json::parse(text.begin(), text.end(), ParseWatch(reader, at), true, false);
    } catch (const Json::out_of_range&) {
        // A number beyond a double (1e400): nlohmann gives up on it while it reads it.
        reader.fail(at.pointer(), "the number is out of range");
    } catch (const Json::parse_error& e) {
        // e.byte counts from 1 and may point one past the end: the line it falls on.
        const std::size_t at = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
        int line = 1 + int(std::count(text.begin(), text.begin() + std::ptrdiff_t(at), '\n'));
        if (at == text.size() && at > 0 && text.back() == '\n') --line;  // the end of the last line
        throw InputError(source, line, "not valid JSON: " + syntaxMessage(e));
    }
    return reader.scene(root);
}

SceneFile readSceneFile(const std::string& path) { return parseSceneFile(readTextFile(path), path); }

}  // namespace marionette
