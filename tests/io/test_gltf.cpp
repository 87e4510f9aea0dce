#include "test_gltf.hpp"

#include <cmath>
#include <fstream>
#include <numbers>

#include "core/io/image_file.hpp"

namespace testgltf {

namespace {

using marionette::gltf::GltfBuilder;
using marionette::gltf::jsonNumber;
constexpr double kPi = std::numbers::pi;

Eigen::Quaterniond axisAngle(double angle, const Eigen::Vector3d& axis) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
}

Json vec(std::initializer_list<double> v) {
    Json a = Json::array();
    for (double x : v) a.push_back(jsonNumber(float(x)));
    return a;
}

// A node's JSON for a TRS; the truth gets the float-rounded values the file holds.
Json trsNode(Truth& truth, const std::string& name, int parent, const Vec3& t, const Eigen::Quaterniond& r0,
             const Vec3& s = Vec3::Ones()) {
    const Eigen::Quaternionf r = r0.cast<float>().normalized();
    Json n = {{"name", name}};
    if (t != Vec3::Zero()) n["translation"] = vec({t.x(), t.y(), t.z()});
    if (r.coeffs() != Eigen::Quaternionf::Identity().coeffs()) n["rotation"] = vec({r.x(), r.y(), r.z(), r.w()});
    if (s != Vec3::Ones()) n["scale"] = vec({s.x(), s.y(), s.z()});
    // What the reader sees: the JSON's float values (shortest decimals read back exactly).
    truth.nodes.push_back({name, parent, trs(t, r.cast<double>(), s)});
    return n;
}

void setChildren(Json& nodes, const Truth& truth) {
    for (std::size_t i = 0; i < truth.nodes.size(); ++i) {
        const int p = truth.nodes[i].parent;
        if (p >= 0) nodes[std::size_t(p)]["children"].push_back(int(i));
    }
}

// Packed data as an accessor of `componentType`.
template <class T>
int addData(GltfBuilder& b, const std::vector<T>& data, int componentType, const char* type, std::size_t count,
            bool normalized = false, int target = 0) {
    const int view = b.addView(data.data(), data.size() * sizeof(T), target);
    return b.addAccessor(view, componentType, count, type, {}, {}, normalized);
}

int addPositions(GltfBuilder& b, const std::vector<Vec3>& p) {
    std::vector<float> f;
    for (const Vec3& v : p) f.insert(f.end(), {v.x(), v.y(), v.z()});
    return b.addFloats(f, 3, "VEC3", marionette::gltf::kArrayBuffer, true);
}

int addUvs(GltfBuilder& b, const std::vector<Vec2>& uv) {
    std::vector<float> f;
    for (const Vec2& v : uv) f.insert(f.end(), {v.x(), v.y()});
    return b.addFloats(f, 2, "VEC2", marionette::gltf::kArrayBuffer, false);
}

int addMatrices(GltfBuilder& b, const std::vector<Eigen::Matrix4d>& m) {
    std::vector<float> f;
    for (const auto& x : m)
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) f.push_back(float(x(r, c)));
    return addData(b, f, marionette::gltf::kFloat, "MAT4", m.size());
}

// The truth's inverse binds as the file holds them (float).
Eigen::Matrix4d asFloat(const Eigen::Matrix4d& m) { return m.cast<float>().cast<double>(); }

File finish(GltfBuilder& b, Truth truth) {
    File f;
    b.finish(true);  // pads the buffer; the JSON gets its buffers entry
    f.json = b.json;
    f.json["buffers"] = Json::array({{{"byteLength", b.bin.size()}}});
    f.bin = b.bin;
    f.truth = std::move(truth);
    return f;
}

// Vertices around a point, in bind space.
Vec3 around(const Eigen::Matrix4d& bindWorld, double x, double y, double z) {
    const Eigen::Vector4d p = bindWorld * Eigen::Vector4d(x, y, z, 1.0);
    return p.head<3>().cast<float>();
}

}  // namespace

Eigen::Matrix4d trs(const Vec3& t, const Eigen::Quaterniond& r, const Vec3& s) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topLeftCorner<3, 3>() = r.normalized().toRotationMatrix() * s.cast<double>().asDiagonal();
    m.block<3, 1>(0, 3) = t.cast<double>();
    return m;
}

Eigen::Matrix4d Truth::world(int node) const {
    Eigen::Matrix4d w = Eigen::Matrix4d::Identity();
    for (int n = node; n >= 0; n = nodes[std::size_t(n)].parent) w = nodes[std::size_t(n)].local * w;
    return w;
}

std::vector<Vec3> Truth::expectedSkinned(int skin, const std::vector<Eigen::Matrix4d>& local) const {
    auto worldOf = [&](int node) {
        Eigen::Matrix4d w = Eigen::Matrix4d::Identity();
        for (int n = node; n >= 0; n = nodes[std::size_t(n)].parent)
            w = (local.empty() ? nodes[std::size_t(n)].local : local[std::size_t(n)]) * w;
        return w;
    };
    std::vector<Vec3> out;
    for (std::size_t v = 0; v < positions[std::size_t(skin)].size(); ++v) {
        const auto& inf = influences[std::size_t(skin)][v];
        double sum = 0;
        for (const Influence& i : inf) sum += i.weight;
        Eigen::Vector4d p = Eigen::Vector4d::Zero();
        const Eigen::Vector4d rest(positions[std::size_t(skin)][v].x(), positions[std::size_t(skin)][v].y(),
                                   positions[std::size_t(skin)][v].z(), 1.0);
        for (const Influence& i : inf) {
            const int node = skinJoints[std::size_t(skin)][std::size_t(i.joint)];
            p += (i.weight / sum) * (worldOf(node) * inverseBinds[std::size_t(skin)][std::size_t(i.joint)] * rest);
        }
        out.push_back(p.head<3>().cast<float>());
    }
    return out;
}

std::string File::gltfText() const {
    GltfBuilder b;
    b.json = json;
    b.json.erase("buffers");
    b.bin = bin;
    const auto bytes = b.finish(false);
    return {bytes.begin(), bytes.end()};
}

std::vector<std::uint8_t> File::glbBytes() const {
    GltfBuilder b;
    b.json = json;
    b.json.erase("buffers");
    b.bin = bin;
    return b.finish(true);
}

std::string File::write(const std::string& dir, const std::string& name) const {
    const std::string path = dir + "/" + name;
    std::ofstream out(path, std::ios::binary);
    if (name.size() > 4 && name.substr(name.size() - 4) == ".glb") {
        const auto bytes = glbBytes();
        out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    } else {
        out << gltfText();
    }
    return path;
}

File richCharacter() {
    GltfBuilder b;
    Truth t;
    const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();
    Json nodes = Json::array();
    nodes.push_back(trsNode(t, "Armature", -1, {0.1f, 0.2f, -0.3f}, axisAngle(0.5, Y), {1.25f, 1.25f, 1.25f}));  // 0
    nodes.push_back(trsNode(t, "Hips", 0, {0, 1, 0}, axisAngle(0.3, X)));                                       // 1
    nodes.push_back(trsNode(t, "Spine", 1, {0, 0.5f, 0}, axisAngle(-0.4, Z)));                                  // 2
    nodes.push_back(trsNode(t, "Group", 2, {0.1f, 0.2f, 0}, axisAngle(0.7, Y)));                                // 3
    nodes.push_back(trsNode(t, "Head", 3, {0, 0.3f, 0}, axisAngle(0.2, X), {1.0f, 1.1f, 0.9f}));                // 4
    nodes.push_back(trsNode(t, "Arm", 2, {0.4f, 0, 0}, axisAngle(1.0, Z)));                                     // 5
    nodes.push_back(trsNode(t, "Hand", 5, {0.3f, 0, 0}, Eigen::Quaterniond::Identity()));                      // 6
    nodes.push_back(trsNode(t, "Leg", 1, {0.2f, -0.5f, 0}, axisAngle(0.1, X)));                                 // 7
    nodes.push_back(trsNode(t, "Foot", 7, {0, -0.4f, 0.1f}, Eigen::Quaterniond::Identity()));                  // 8
    nodes.push_back(trsNode(t, "Toe", 8, {0, 0, 0.15f}, axisAngle(-0.3, X)));                                   // 9
    // The mesh nodes: a transform of its own on one (the spec says to ignore it).
    nodes.push_back(trsNode(t, "BodyMesh", -1, {5, 5, 5}, axisAngle(1.0, Y)));  // 10
    nodes.push_back(trsNode(t, "HeadMesh", -1, {0, 0, 0}, Eigen::Quaterniond::Identity()));  // 11
    nodes[10]["mesh"] = 0;
    nodes[10]["skin"] = 0;
    nodes[11]["mesh"] = 1;
    nodes[11]["skin"] = 0;
    setChildren(nodes, t);

    // The skin's joints, not in node order: joint 0 is Spine, joint 1 Hips.
    const std::vector<int> joints = {2, 1, 4, 5, 6, 7, 8, 9};
    t.skinJoints = {joints};
    // The bind pose differs from the rest pose: the arm was straighter, the hips lower.
    std::vector<Eigen::Matrix4d> bindLocal;
    for (const Node& n : t.nodes) bindLocal.push_back(n.local);
    bindLocal[5] = trs({0.4f, 0, 0}, axisAngle(0.2, Z));
    bindLocal[1] = trs({0, 0.9f, 0}, axisAngle(0.3, X));
    auto bindWorld = [&](int node) {
        Eigen::Matrix4d w = Eigen::Matrix4d::Identity();
        for (int n = node; n >= 0; n = t.nodes[std::size_t(n)].parent) w = bindLocal[std::size_t(n)] * w;
        return w;
    };
    std::vector<Eigen::Matrix4d> ibm;
    for (int node : joints) ibm.push_back(asFloat(bindWorld(node).inverse()));
    t.inverseBinds = {ibm};

    // Mesh 0, primitive 0: triangles, 8 influences on the first four vertices, float
    // weights, two positions replaced by a sparse accessor, two UV sets.
    std::vector<Vec3> p0;
    std::vector<std::vector<Influence>> i0;
    for (int k = 0; k < 12; ++k) {
        const int j = k % 8;
        p0.push_back(around(bindWorld(joints[std::size_t(j)]), 0.05 * k, 0.1, -0.02 * k));
        if (k < 4) {
            std::vector<Influence> eight;
            const double w8[8] = {0.25, 0.1875, 0.15625, 0.125, 0.09375, 0.0625, 0.0625, 0.0625};  // sum 1 exactly
            for (int q = 0; q < 8; ++q) eight.push_back({(q + k) % 8, w8[q]});
            i0.push_back(eight);
        } else {
            i0.push_back({{j, 0.7}, {(j + 1) % 8, 0.3}});
        }
    }
    std::vector<Vec3> dense = p0;
    dense[3] = dense[7] = Vec3(9, 9, 9);  // replaced by the sparse values
    std::vector<std::uint8_t> j0(48, 0), j1(48, 0);
    std::vector<float> w0(48, 0), w1(48, 0);
    for (int v = 0; v < 12; ++v)
        for (std::size_t q = 0; q < i0[std::size_t(v)].size(); ++q) {
            auto& js = q < 4 ? j0 : j1;
            auto& ws = q < 4 ? w0 : w1;
            js[std::size_t(v) * 4 + q % 4] = std::uint8_t(i0[std::size_t(v)][q].joint);
            ws[std::size_t(v) * 4 + q % 4] = float(i0[std::size_t(v)][q].weight);
            i0[std::size_t(v)][q].weight = double(float(i0[std::size_t(v)][q].weight));
        }
    const int pos0 = addPositions(b, dense);
    {
        const std::vector<std::uint8_t> idx = {3, 7};
        const std::vector<float> val = {p0[3].x(), p0[3].y(), p0[3].z(), p0[7].x(), p0[7].y(), p0[7].z()};
        const int iv = b.addView(idx.data(), idx.size());
        const int vv = b.addView(val.data(), val.size() * 4);
        b.json["accessors"][std::size_t(pos0)]["sparse"] = {
            {"count", 2}, {"indices", {{"bufferView", iv}, {"componentType", 5121}}}, {"values", {{"bufferView", vv}}}};
        // min/max must cover the substituted values too
        Json lo = Json::array(), hi = Json::array();
        for (int c = 0; c < 3; ++c) {
            float mn = 1e30f, mx = -1e30f;
            for (const Vec3& p : p0) mn = std::min(mn, p[c]), mx = std::max(mx, p[c]);
            lo.push_back(jsonNumber(mn));
            hi.push_back(jsonNumber(mx));
        }
        b.json["accessors"][std::size_t(pos0)]["min"] = lo;
        b.json["accessors"][std::size_t(pos0)]["max"] = hi;
    }
    std::vector<Vec2> uv0, uv1;
    for (int k = 0; k < 12; ++k) uv0.push_back(Vec2(0.9f, 0.9f)), uv1.push_back(Vec2(k / 11.0f, (k % 3) / 2.0f));
    std::vector<std::uint16_t> idx0 = {0, 1, 2, 2, 3, 0, 4, 5, 6, 6, 7, 4, 8, 9, 10, 10, 11, 8};
    Json prim0 = {{"attributes",
                   {{"POSITION", pos0},
                    {"TEXCOORD_0", addUvs(b, uv0)},
                    {"TEXCOORD_1", addUvs(b, uv1)},
                    {"JOINTS_0", addData(b, j0, 5121, "VEC4", 12)},
                    {"WEIGHTS_0", addData(b, w0, 5126, "VEC4", 12)},
                    {"JOINTS_1", addData(b, j1, 5121, "VEC4", 12)},
                    {"WEIGHTS_1", addData(b, w1, 5126, "VEC4", 12)}}},
                  {"indices", addData(b, idx0, 5123, "SCALAR", idx0.size())},
                  {"material", 0}};

    // Mesh 0, primitive 1: a triangle strip without indices, unsigned short joints,
    // normalized unsigned byte weights.
    std::vector<Vec3> p1;
    std::vector<std::vector<Influence>> i1;
    std::vector<std::uint16_t> j1s;
    std::vector<std::uint8_t> w1b;
    for (int k = 0; k < 6; ++k) {
        const int j = 3 + k % 2;
        p1.push_back(around(bindWorld(joints[std::size_t(j)]), 0.1 * (k / 2), 0.05 * (k % 2), 0.0));
        const std::uint8_t a = std::uint8_t(200 - 20 * k), c = std::uint8_t(255 - a);
        j1s.insert(j1s.end(), {std::uint16_t(j), std::uint16_t(j == 3 ? 1 : 2), 0, 0});
        w1b.insert(w1b.end(), {a, c, 0, 0});
        i1.push_back({{j, a / 255.0}, {j == 3 ? 1 : 2, c / 255.0}});
    }
    Json prim1 = {{"attributes",
                   {{"POSITION", addPositions(b, p1)},
                    {"JOINTS_0", addData(b, j1s, 5123, "VEC4", 6)},
                    {"WEIGHTS_0", addData(b, w1b, 5121, "VEC4", 6, true)}}},
                  {"mode", 5},
                  {"material", 1}};

    // Mesh 1, primitive 0: a fan with unsigned byte indices and normalized unsigned short
    // weights; primitive 1: points, which are not loaded.
    std::vector<Vec3> p2;
    std::vector<std::vector<Influence>> i2;
    std::vector<std::uint8_t> j2;
    std::vector<std::uint16_t> w2;
    for (int k = 0; k < 5; ++k) {
        const double a = 2 * kPi * k / 5;
        p2.push_back(around(bindWorld(4), 0.1 * std::cos(a), 0.1 * std::sin(a), 0.05));
        const std::uint16_t x = std::uint16_t(40000 + 3000 * k), y = std::uint16_t(65535 - x);
        j2.insert(j2.end(), {2, 0, 0, 0});
        w2.insert(w2.end(), {x, y, 0, 0});
        i2.push_back({{2, x / 65535.0}, {0, y / 65535.0}});
    }
    const std::vector<std::uint8_t> idx2 = {0, 1, 2, 3, 4};
    const int pos2 = addPositions(b, p2);
    const int j2a = addData(b, j2, 5121, "VEC4", 5), w2a = addData(b, w2, 5123, "VEC4", 5, true);
    Json prim2 = {{"attributes", {{"POSITION", pos2}, {"JOINTS_0", j2a}, {"WEIGHTS_0", w2a}}},
                  {"indices", addData(b, idx2, 5121, "SCALAR", 5)},
                  {"mode", 6}};
    Json prim3 = {{"attributes", {{"POSITION", pos2}, {"JOINTS_0", j2a}, {"WEIGHTS_0", w2a}}}, {"mode", 0}};

    // The convention's vertex order: HeadMesh (node 11, first in the scene) then BodyMesh.
    t.positions = {p2};
    t.influences = {i2};
    for (auto* p : {&p0, &p1}) t.positions[0].insert(t.positions[0].end(), p->begin(), p->end());
    for (auto* i : {&i0, &i1}) t.influences[0].insert(t.influences[0].end(), i->begin(), i->end());

    // A 2x2 texture for material 0.
    marionette::TextureImage image;
    image.width = image.height = 2;
    image.rgba = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
    const auto png = marionette::encodePng(image);
    const int imageView = b.addView(png.data(), png.size());
    b.append("images", {{"bufferView", imageView}, {"mimeType", "image/png"}});
    b.append("textures", {{"source", 0}});
    b.append("materials", {{"name", "skin"},
                           {"pbrMetallicRoughness", {{"baseColorFactor", vec({1, 0.8, 0.6, 1})},
                                                     {"baseColorTexture", {{"index", 0}, {"texCoord", 1}}}}}});
    b.append("materials", {{"name", "cloth"}, {"pbrMetallicRoughness", {{"baseColorFactor", vec({0.2, 0.3, 0.9, 1})}}}});

    b.json["asset"] = {{"version", "2.0"}, {"generator", "marionette tests"}};
    b.json["nodes"] = nodes;
    b.json["meshes"] = Json::array({{{"name", "Body"}, {"primitives", Json::array({prim0, prim1})}},
                                    {{"name", "Head"}, {"primitives", Json::array({prim2, prim3})}}});
    b.json["skins"] = Json::array({{{"name", "Rig"}, {"joints", joints}, {"inverseBindMatrices", addMatrices(b, ibm)}}});
    b.json["scenes"] = Json::array({{{"nodes", {0, 11, 10}}}});
    b.json["scene"] = 0;

    // "Wave": Hips translation (LINEAR), Arm rotation (CUBICSPLINE), Head scale (STEP),
    // Group rotation (LINEAR; a node that is not a joint of the skin), and BodyMesh's
    // translation, which is outside the skeleton and left out.
    const std::vector<float> times3 = {0.0f, 0.5f, 1.25f}, times2 = {0.25f, 1.0f};
    const int in3 = b.addFloats(times3, 1, "SCALAR", 0, true), in2 = b.addFloats(times2, 1, "SCALAR", 0, true);
    const std::vector<float> hips = {0, 1, 0, 0, 1.2f, 0.1f, 0.05f, 1, 0};
    const Eigen::Quaternionf a0 = axisAngle(1.0, Z).cast<float>(), a1 = axisAngle(0.4, Z).cast<float>();
    const std::vector<float> arm = {0, 0, 0.1f, 0,  a0.x(), a0.y(), a0.z(), a0.w(), 0, 0, -0.2f, 0.1f,
                                    0, 0, 0.3f, 0,  a1.x(), a1.y(), a1.z(), a1.w(), 0, 0, 0,     0};
    const std::vector<float> head = {1, 1.1f, 0.9f, 1.5f, 1.5f, 1.5f};
    const Eigen::Quaternionf g0 = axisAngle(0.7, Y).cast<float>(), g1 = axisAngle(-0.2, Y).cast<float>();
    const std::vector<float> group = {g0.x(), g0.y(), g0.z(), g0.w(), g1.x(), g1.y(), g1.z(), g1.w(),
                                      g0.x(), g0.y(), g0.z(), g0.w()};
    const std::vector<float> body = {5, 5, 5, 6, 5, 5, 5, 5, 5};
    Json samplers = Json::array(
        {{{"input", in3}, {"output", b.addFloats(hips, 3, "VEC3", 0, false)}},
         {{"input", in2}, {"interpolation", "CUBICSPLINE"}, {"output", b.addFloats(arm, 4, "VEC4", 0, false)}},
         {{"input", in2}, {"interpolation", "STEP"}, {"output", b.addFloats(head, 3, "VEC3", 0, false)}},
         {{"input", in3}, {"interpolation", "LINEAR"}, {"output", b.addFloats(group, 4, "VEC4", 0, false)}},
         {{"input", in3}, {"output", b.addFloats(body, 3, "VEC3", 0, false)}}});
    Json channels = Json::array({{{"sampler", 0}, {"target", {{"node", 1}, {"path", "translation"}}}},
                                 {{"sampler", 1}, {"target", {{"node", 5}, {"path", "rotation"}}}},
                                 {{"sampler", 2}, {"target", {{"node", 4}, {"path", "scale"}}}},
                                 {{"sampler", 3}, {"target", {{"node", 3}, {"path", "rotation"}}}},
                                 {{"sampler", 4}, {"target", {{"node", 10}, {"path", "translation"}}}}});
    b.json["animations"] = Json::array({{{"name", "Wave"}, {"channels", channels}, {"samplers", samplers}}});
    return finish(b, std::move(t));
}

File twoSkins() {
    GltfBuilder b;
    Truth t;
    Json nodes = Json::array();
    nodes.push_back(trsNode(t, "A0", -1, {0, 0, 0}, Eigen::Quaterniond::Identity()));
    nodes.push_back(trsNode(t, "A1", 0, {0, 1, 0}, axisAngle(0.4, Eigen::Vector3d::UnitZ())));
    nodes.push_back(trsNode(t, "B0", -1, {2, 0, 0}, Eigen::Quaterniond::Identity()));
    nodes.push_back(trsNode(t, "B1", 2, {0, 1, 0}, Eigen::Quaterniond::Identity()));
    nodes.push_back(trsNode(t, "Mesh", -1, {0, 0, 0}, Eigen::Quaterniond::Identity()));
    nodes[4]["mesh"] = 0;
    nodes[4]["skin"] = 0;
    setChildren(nodes, t);
    t.skinJoints = {{0, 1}, {2, 3}};
    std::vector<Eigen::Matrix4d> ibmA = {asFloat(t.world(0).inverse()), asFloat(t.world(1).inverse())};
    t.inverseBinds = {ibmA, {asFloat(t.world(2).inverse()), asFloat(t.world(3).inverse())}};
    std::vector<Vec3> p = {{0.1f, 0, 0}, {-0.1f, 0, 0}, {0, 0.9f, 0.1f}, {0.1f, 1.5f, 0}};
    for (Vec3& v : p) v = around(t.world(0), v.x(), v.y(), v.z());
    std::vector<std::uint8_t> j = {0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0};
    std::vector<float> w = {1, 0, 0, 0, 1, 0, 0, 0, 0.5f, 0.5f, 0, 0, 1, 0, 0, 0};
    t.positions = {p, {}};
    t.influences = {{{{0, 1}}, {{0, 1}}, {{0, 0.5}, {1, 0.5}}, {{1, 1}}}, {}};
    const std::vector<std::uint16_t> idx = {0, 1, 2, 1, 3, 2};
    Json prim = {{"attributes",
                  {{"POSITION", addPositions(b, p)}, {"JOINTS_0", addData(b, j, 5121, "VEC4", 4)}, {"WEIGHTS_0", addData(b, w, 5126, "VEC4", 4)}}},
                 {"indices", addData(b, idx, 5123, "SCALAR", 6)}};
    b.json["asset"] = {{"version", "2.0"}};
    b.json["nodes"] = nodes;
    b.json["meshes"] = Json::array({{{"primitives", Json::array({prim})}}});
    b.json["skins"] = Json::array({{{"name", "Alpha"}, {"joints", {0, 1}}, {"inverseBindMatrices", addMatrices(b, ibmA)}},
                                   {{"name", "Beta"}, {"joints", {2, 3}}, {"inverseBindMatrices", addMatrices(b, t.inverseBinds[1])}}});
    b.json["scenes"] = Json::array({{{"nodes", {0, 2, 4}}}});
    b.json["scene"] = 0;
    return finish(b, std::move(t));
}

File matrixNodes() {
    GltfBuilder b;
    Truth t;
    Json nodes = Json::array();
    const Eigen::Matrix4d m0 = trs({0.5f, 0, 0}, axisAngle(0.8, Eigen::Vector3d(1, 1, 0)), {2, 2, 2});
    const Eigen::Matrix4d m1 = trs({0, 1, 0}, axisAngle(-0.5, Eigen::Vector3d(0, 0, 1)));
    for (const auto& [name, m, parent] : {std::tuple{"M0", m0, -1}, std::tuple{"M1", m1, 0}}) {
        Json mat = Json::array();
        Eigen::Matrix4d asStored;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) {
                mat.push_back(jsonNumber(float(m(r, c))));
                asStored(r, c) = double(float(m(r, c)));
            }
        nodes.push_back({{"name", name}, {"matrix", mat}});
        t.nodes.push_back({name, parent, asStored});
    }
    nodes.push_back({{"name", "Mesh"}, {"mesh", 0}, {"skin", 0}});
    t.nodes.push_back({"Mesh", -1, Eigen::Matrix4d::Identity()});
    setChildren(nodes, t);
    t.skinJoints = {{0, 1}};
    t.inverseBinds = {{Eigen::Matrix4d::Identity(), Eigen::Matrix4d::Identity()}};  // none in the file
    std::vector<Vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    t.positions = {p};
    t.influences = {{{{0, 1}}, {{1, 1}}, {{0, 0.25}, {1, 0.75}}}};
    std::vector<std::uint8_t> j = {0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0};
    std::vector<float> w = {1, 0, 0, 0, 1, 0, 0, 0, 0.25f, 0.75f, 0, 0};
    Json prim = {{"attributes",
                  {{"POSITION", addPositions(b, p)}, {"JOINTS_0", addData(b, j, 5121, "VEC4", 3)}, {"WEIGHTS_0", addData(b, w, 5126, "VEC4", 3)}}}};
    b.json["asset"] = {{"version", "2.0"}};
    b.json["nodes"] = nodes;
    b.json["meshes"] = Json::array({{{"primitives", Json::array({prim})}}});
    b.json["skins"] = Json::array({{{"joints", {0, 1}}}});
    b.json["scenes"] = Json::array({{{"nodes", {0, 2}}}});
    return finish(b, std::move(t));
}

File staticMesh() {
    GltfBuilder b;
    Truth t;
    Json nodes = Json::array();
    nodes.push_back(trsNode(t, "Parent", -1, {1, 2, 3}, axisAngle(0.5, Eigen::Vector3d::UnitY()), {2, 2, 2}));
    nodes.push_back(trsNode(t, "Box", 0, {0, 1, 0}, Eigen::Quaterniond::Identity()));
    nodes[1]["mesh"] = 0;
    setChildren(nodes, t);
    std::vector<Vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    std::vector<Vec3> placed;
    for (const Vec3& v : p) placed.push_back((t.world(1) * Eigen::Vector4d(v.x(), v.y(), v.z(), 1)).head<3>().cast<float>());
    t.positions = {placed};
    Json prim = {{"attributes", {{"POSITION", addPositions(b, p)}}}};
    b.json["asset"] = {{"version", "2.0"}};
    b.json["nodes"] = nodes;
    b.json["meshes"] = Json::array({{{"primitives", Json::array({prim})}}});
    b.json["scenes"] = Json::array({{{"nodes", {0}}}});
    return finish(b, std::move(t));
}

File sharedAccessors() {
    GltfBuilder b;
    Truth t;
    Json nodes = Json::array();
    nodes.push_back(trsNode(t, "Root", -1, {0, 0, 0}, Eigen::Quaterniond::Identity()));
    nodes.push_back(trsNode(t, "Mesh", -1, {0, 0, 0}, Eigen::Quaterniond::Identity()));
    nodes[1]["mesh"] = 0;
    nodes[1]["skin"] = 0;
    std::vector<Vec3> p = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    std::vector<std::uint8_t> j(16, 0);
    std::vector<float> w = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
    const int pos = addPositions(b, p), ja = addData(b, j, 5121, "VEC4", 4), wa = addData(b, w, 5126, "VEC4", 4);
    const std::vector<std::uint16_t> a = {0, 1, 2}, c = {0, 2, 3};
    Json attributes = {{"POSITION", pos}, {"JOINTS_0", ja}, {"WEIGHTS_0", wa}};
    Json prims = Json::array({{{"attributes", attributes}, {"indices", addData(b, a, 5123, "SCALAR", 3)}, {"material", 0}},
                              {{"attributes", attributes}, {"indices", addData(b, c, 5123, "SCALAR", 3)}, {"material", 1}}});
    t.skinJoints = {{0}};
    t.inverseBinds = {{Eigen::Matrix4d::Identity()}};
    t.positions = {p};
    t.influences = {{{{0, 1}}, {{0, 1}}, {{0, 1}}, {{0, 1}}}};
    b.json["asset"] = {{"version", "2.0"}};
    b.json["nodes"] = nodes;
    b.json["materials"] = Json::array({{{"name", "red"}, {"pbrMetallicRoughness", {{"baseColorFactor", vec({1, 0, 0, 1})}}}},
                                       {{"name", "green"}, {"pbrMetallicRoughness", {{"baseColorFactor", vec({0, 1, 0, 1})}}}}});
    b.json["meshes"] = Json::array({{{"primitives", prims}}});
    b.json["skins"] = Json::array({{{"joints", {0}}}});
    b.json["scenes"] = Json::array({{{"nodes", {0, 1}}}});
    return finish(b, std::move(t));
}

File texturedQuad() {
    GltfBuilder b;
    Truth t;
    Json nodes = Json::array();
    nodes.push_back(trsNode(t, "Root", -1, {0, 0, 0}, Eigen::Quaterniond::Identity()));
    nodes.push_back(trsNode(t, "Quad", -1, {0, 0, 0}, Eigen::Quaterniond::Identity()));
    nodes[1]["mesh"] = 0;
    nodes[1]["skin"] = 0;
    // A unit quad in the XY plane facing +Z; glTF UVs (origin top left): (0,0) at the top left.
    const std::vector<Vec3> p = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    const std::vector<Vec2> uv = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    std::vector<std::uint8_t> j(16, 0);
    std::vector<float> w = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
    const std::vector<std::uint16_t> idx = {0, 1, 2, 0, 2, 3};
    marionette::TextureImage image;
    image.width = image.height = 4;
    const std::uint8_t colors[4][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 255}};
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            const auto* c = colors[(y >= 2) * 2 + (x >= 2)];
            image.rgba.insert(image.rgba.end(), {c[0], c[1], c[2], 255});
        }
    const auto png = marionette::encodePng(image);
    const int imageView = b.addView(png.data(), png.size());
    b.append("images", {{"bufferView", imageView}, {"mimeType", "image/png"}});
    b.append("samplers", {{"magFilter", 9728}, {"minFilter", 9728}});  // nearest: crisp quadrants
    b.append("textures", {{"source", 0}, {"sampler", 0}});
    b.append("materials", {{"name", "quadrants"}, {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}, {"metallicFactor", 0}}}});
    Json prim = {{"attributes",
                  {{"POSITION", addPositions(b, p)},
                   {"TEXCOORD_0", addUvs(b, uv)},
                   {"JOINTS_0", addData(b, j, 5121, "VEC4", 4)},
                   {"WEIGHTS_0", addData(b, w, 5126, "VEC4", 4)}}},
                 {"indices", addData(b, idx, 5123, "SCALAR", 6)},
                 {"material", 0}};
    t.skinJoints = {{0}};
    t.inverseBinds = {{Eigen::Matrix4d::Identity()}};
    t.positions = {p};
    t.influences = {{{{0, 1}}, {{0, 1}}, {{0, 1}}, {{0, 1}}}};
    b.json["asset"] = {{"version", "2.0"}};
    b.json["nodes"] = nodes;
    b.json["meshes"] = Json::array({{{"primitives", Json::array({prim})}}});
    b.json["skins"] = Json::array({{{"joints", {0}}}});
    b.json["scenes"] = Json::array({{{"nodes", {0, 1}}}});
    return finish(b, std::move(t));
}

}  // namespace testgltf
