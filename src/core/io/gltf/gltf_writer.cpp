#include "core/io/gltf/gltf_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "core/io/atomic_file.hpp"
#include "core/io/gltf/gltf_animation_writer.hpp"
#include "core/io/gltf/gltf_builder.hpp"
#include "core/io/gltf/gltf_rotation_resampling.hpp"
#include "core/io/image_file.hpp"
#include "core/rig/uv_seams.hpp"

namespace marionette {

namespace {

using gltf::GltfBuilder;
using gltf::Json;
using gltf::jsonNumber;

// The renderer's clay color (render/view_options.hpp, sRGB) as a linear base color: what a
// character without materials looks like elsewhere too.
const Vec4 kDefaultBaseColor(0.6038f, 0.4480f, 0.3185f, 1.0f);

Json numbers(std::initializer_list<float> values) {
    Json a = Json::array();
    for (float v : values) a.push_back(jsonNumber(v));
    return a;
}

Json nodeFor(const Joint& joint) {
    Json node = {{"name", joint.name}};
    const Transform& t = joint.rest;
    if (t.translation != Vec3::Zero()) node["translation"] = numbers({t.translation.x(), t.translation.y(), t.translation.z()});
    const Quat q = t.rotation.normalized();
    if (q.coeffs() != Quat::Identity().coeffs()) node["rotation"] = numbers({q.x(), q.y(), q.z(), q.w()});
    if (t.scale != Vec3::Ones()) node["scale"] = numbers({t.scale.x(), t.scale.y(), t.scale.z()});
    return node;
}

struct TextureTable {
    std::map<const TextureImage*, int> index;  // image -> glTF texture
    int sampler = -1;
};

int textureFor(GltfBuilder& b, TextureTable& table, const std::shared_ptr<const TextureImage>& image) {
    auto found = table.index.find(image.get());
    if (found != table.index.end()) return found->second;
    if (table.sampler < 0)
        table.sampler = b.append("samplers", {{"magFilter", 9729}, {"minFilter", 9987}});  // linear, trilinear mipmaps
    const std::vector<std::uint8_t> png = encodePng(*image);
    const int view = b.addView(png.data(), png.size());
    const int source = b.append("images", {{"bufferView", view}, {"mimeType", "image/png"}});
    const int texture = b.append("textures", {{"sampler", table.sampler}, {"source", source}});
    table.index.emplace(image.get(), texture);
    return texture;
}

// The character's materials as glTF's; returns the index of its first one.
int writeMaterials(GltfBuilder& b, TextureTable& textures, const Character& c) {
    const int first = b.json.contains("materials") ? int(b.json["materials"].size()) : 0;
    auto add = [&](const std::string& name, const Vec4& color, const std::shared_ptr<const TextureImage>& image) {
        Json pbr = {{"metallicFactor", 0}};
        if (color != Vec4::Ones())
            pbr["baseColorFactor"] = numbers({std::clamp(color.x(), 0.0f, 1.0f), std::clamp(color.y(), 0.0f, 1.0f),
                                             std::clamp(color.z(), 0.0f, 1.0f), std::clamp(color.w(), 0.0f, 1.0f)});
        if (image && !image->rgba.empty() && c.mesh.hasUvs()) pbr["baseColorTexture"] = {{"index", textureFor(b, textures, image)}};
        // Marionette draws both sides of every triangle (meshes with mixed winding look
        // right); the material says so, so that other viewers do the same.
        b.append("materials", {{"name", name}, {"pbrMetallicRoughness", std::move(pbr)}, {"doubleSided", true}});
    };
    if (c.materials.empty()) add(c.name, kDefaultBaseColor, nullptr);
    for (const Material& m : c.materials) add(m.name, m.baseColor, m.baseColorTexture);
    return first;
}

// The character's nodes, skin and mesh; returns each joint's node.
std::vector<int> writeCharacter(GltfBuilder& b, TextureTable& textures, const Character& c, Json& sceneNodes) {
    const Skeleton& s = c.skeleton;
    const int base = b.json.contains("nodes") ? int(b.json["nodes"].size()) : 0;
    std::vector<int> nodeOfJoint(std::size_t(s.size()));
    for (int j = 0; j < s.size(); ++j) {
        Json node = nodeFor(s.joint(j));
        if (!s.children(j).empty()) {
            Json children = Json::array();
            for (int child : s.children(j)) children.push_back(base + child);
            node["children"] = std::move(children);
        }
        nodeOfJoint[std::size_t(j)] = b.append("nodes", std::move(node));
    }
    sceneNodes.push_back(base + s.root());

    // Inverse binds, column-major, one MAT4 per joint.
    std::vector<float> binds;
    binds.reserve(std::size_t(s.size()) * 16);
    for (const Affine& a : c.inverseBinds) {
        Mat4 m = a.matrix();
        m.row(3) = Eigen::RowVector4f(0, 0, 0, 1);
        for (int col = 0; col < 4; ++col)
            for (int row = 0; row < 4; ++row) binds.push_back(m(row, col));
    }
    const int bindView = b.addView(binds.data(), binds.size() * sizeof(float));
    const int bindAccessor = b.addAccessor(bindView, gltf::kFloat, std::size_t(s.size()), "MAT4");
    Json joints = Json::array();
    for (int j = 0; j < s.size(); ++j) joints.push_back(nodeOfJoint[std::size_t(j)]);
    const int skin = b.append("skins", {{"name", c.name},
                                        {"inverseBindMatrices", bindAccessor},
                                        {"skeleton", base + s.root()},
                                        {"joints", std::move(joints)}});
    // A skeleton without a mesh keeps its skin (nothing uses it): read back, it is a character again.
    if (!c.hasMesh() || c.mesh.triangleCount() == 0) return nodeOfJoint;

    // Vertices: the mesh's own, then the copies that UV seams need.
    const Mesh& mesh = c.mesh;
    const SplitMesh split = splitAtUvSeams(mesh);
    const std::size_t n = split.identity() ? mesh.positions.size() : split.vertex.size();
    auto source = [&](std::size_t v) { return split.identity() ? v : std::size_t(split.vertex[v]); };
    const std::vector<Triangle>& triangles = split.identity() ? mesh.triangles : split.triangles;

    std::vector<Vec3> restNormals;
    vertexNormals(mesh.positions, mesh.triangles, restNormals);
    std::vector<float> positions(3 * n), normals(3 * n), uvs;
    for (std::size_t v = 0; v < n; ++v) {
        const Vec3& p = mesh.positions[source(v)];
        Vec3 nrm = restNormals[source(v)];
        if (!(nrm.squaredNorm() > 0.5f)) nrm = Vec3::UnitY();  // an unused or degenerate vertex: any unit normal
        for (int k = 0; k < 3; ++k) positions[3 * v + std::size_t(k)] = p[k], normals[3 * v + std::size_t(k)] = nrm[k];
    }
    Json attributes = {{"POSITION", b.addFloats(positions, 3, "VEC3", gltf::kArrayBuffer, true)},
                       {"NORMAL", b.addFloats(normals, 3, "VEC3", gltf::kArrayBuffer, false)}};
    if (mesh.hasUvs()) {
        uvs.resize(2 * n);
        for (std::size_t v = 0; v < n; ++v) {
            const Vec2 uv = split.identity() ? mesh.uvs[v] : split.uvs[v];
            uvs[2 * v] = uv.x();
            uvs[2 * v + 1] = 1.0f - uv.y();  // glTF's v runs down from the image's top
        }
        attributes["TEXCOORD_0"] = b.addFloats(uvs, 2, "VEC2", gltf::kArrayBuffer, false);
    }

    // Weights: four influences a set, as many sets as the widest row needs, the largest
    // weights first; each row normalized to sum 1 (in double, the float rounding given to
    // the largest weight), as the spec asks.
    const SkinWeights& w = c.weights;
    const int sets = std::max(1, (w.maxInfluences() + 3) / 4);
    const std::size_t slots = std::size_t(sets) * 4;
    if (s.size() > 65536) throw std::runtime_error(c.name + ": more than 65536 joints, more than glTF's joint indices hold");
    std::vector<std::uint32_t> slotJoint(n * slots, 0);
    std::vector<float> slotWeight(n * slots, 0.0f);
    std::vector<std::pair<float, std::uint32_t>> row;
    for (std::size_t v = 0; v < n; ++v) {
        const std::size_t r = source(v);
        row.clear();
        double sum = 0.0;
        for (std::uint32_t k = w.offsets[r]; k < w.offsets[r + 1]; ++k)
            if (w.weights[k] > 0.0f) row.emplace_back(w.weights[k], w.joints[k]), sum += w.weights[k];
        if (row.empty()) row.emplace_back(1.0f, std::uint32_t(s.root())), sum = 1.0;  // nothing to normalize: rigid to the root
        std::stable_sort(row.begin(), row.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
        double floatSum = 0.0;
        for (auto& [weight, joint] : row) floatSum += (weight = static_cast<float>(weight / sum));
        row[0].first = static_cast<float>(row[0].first + (1.0 - floatSum));
        for (std::size_t k = 0; k < row.size(); ++k) {
            slotWeight[v * slots + k] = row[k].first;
            slotJoint[v * slots + k] = row[k].second;
        }
    }
    const bool wideJoints = s.size() > 256;
    for (int set = 0; set < sets; ++set) {
        std::vector<std::uint8_t> joints8(wideJoints ? 0 : 4 * n);
        std::vector<std::uint16_t> joints16(wideJoints ? 4 * n : 0);
        std::vector<float> weights(4 * n);
        for (std::size_t v = 0; v < n; ++v)
            for (std::size_t k = 0; k < 4; ++k) {
                const std::size_t from = v * slots + std::size_t(set) * 4 + k;
                weights[4 * v + k] = slotWeight[from];
                if (wideJoints) joints16[4 * v + k] = std::uint16_t(slotJoint[from]);
                else joints8[4 * v + k] = std::uint8_t(slotJoint[from]);
            }
        const int jointView = wideJoints ? b.addView(joints16.data(), joints16.size() * 2, gltf::kArrayBuffer)
                                         : b.addView(joints8.data(), joints8.size(), gltf::kArrayBuffer);
        attributes["JOINTS_" + std::to_string(set)] =
            b.addAccessor(jointView, wideJoints ? gltf::kUnsignedShort : gltf::kUnsignedByte, n, "VEC4");
        attributes["WEIGHTS_" + std::to_string(set)] = b.addFloats(weights, 4, "VEC4", gltf::kArrayBuffer, false);
    }

    // One primitive per part (and one for triangles no part covers), each with its indices.
    const int firstMaterial = writeMaterials(b, textures, c);
    struct Range {
        std::uint32_t first, count;
        int material;
    };
    std::vector<Range> ranges;
    std::vector<char> covered(triangles.size(), 0);
    for (const MeshPart& part : mesh.parts) {
        const std::uint32_t first = std::min<std::uint32_t>(part.firstTriangle, std::uint32_t(triangles.size()));
        const std::uint32_t count = std::min<std::uint32_t>(part.triangleCount, std::uint32_t(triangles.size()) - first);
        if (count == 0) continue;
        ranges.push_back({first, count, part.material});
        std::fill(covered.begin() + first, covered.begin() + first + count, 1);
    }
    std::vector<Triangle> rest;
    for (std::size_t t = 0; t < triangles.size(); ++t)
        if (!covered[t]) rest.push_back(triangles[t]);
    Json primitives = Json::array();
    auto addPrimitive = [&](const Triangle* tris, std::size_t count, int material) {
        int view = 0, componentType = 0;
        if (n <= 65535) {
            std::vector<std::uint16_t> idx;
            idx.reserve(3 * count);
            for (std::size_t t = 0; t < count; ++t)
                for (std::uint32_t i : tris[t]) idx.push_back(std::uint16_t(i));
            view = b.addView(idx.data(), idx.size() * 2, gltf::kElementArrayBuffer);
            componentType = gltf::kUnsignedShort;
        } else {
            view = b.addView(tris, count * sizeof(Triangle), gltf::kElementArrayBuffer);
            componentType = gltf::kUnsignedInt;
        }
        const int m = material >= 0 && material < int(c.materials.size()) ? firstMaterial + material
                                                                           : (c.materials.empty() ? firstMaterial : -1);
        Json prim = {{"attributes", attributes}, {"indices", b.addAccessor(view, componentType, 3 * count, "SCALAR")}};
        if (m >= 0) prim["material"] = m;
        primitives.push_back(std::move(prim));
    };
    for (const Range& r : ranges) addPrimitive(triangles.data() + r.first, r.count, r.material);
    if (!rest.empty()) addPrimitive(rest.data(), rest.size(), -1);
    const int meshIndex = b.append("meshes", {{"name", c.name}, {"primitives", std::move(primitives)}});
    sceneNodes.push_back(b.append("nodes", {{"name", c.name + " mesh"}, {"mesh", meshIndex}, {"skin", skin}}));
    return nodeOfJoint;
}

}  // namespace

std::vector<std::uint8_t> encodeGltf(const Asset& asset, const GltfWriteOptions& options) {
    const int count = static_cast<int>(asset.characters.size());
    if (options.character >= count)
        throw std::invalid_argument(asset.source + ": no character " + std::to_string(options.character) + " (it has " +
                                    std::to_string(count) + ")");
    GltfBuilder b;
    b.json["asset"] = {{"version", "2.0"}, {"generator", "Marionette 0.1.0"}};
    Json sceneNodes = Json::array();
    TextureTable textures;
    std::vector<int> clipNodes;
    const int clipCharacter = options.character >= 0 ? options.character : 0;
    for (int i = 0; i < count; ++i) {
        if (options.character >= 0 && i != options.character) continue;
        std::vector<int> nodes = writeCharacter(b, textures, *asset.characters[std::size_t(i)], sceneNodes);
        if (i == clipCharacter) clipNodes = std::move(nodes);
    }
    const Skeleton* skeleton = count > 0 ? &asset.characters[std::size_t(clipCharacter)]->skeleton : nullptr;
    if (!asset.clips.empty() && !skeleton) {
        // Clips without a character (a .keys file alone): their joints as plain nodes.
        int joints = 0;
        for (const ClipPtr& clip : asset.clips)
            for (const JointTrack& t : clip->tracks) joints = std::max(joints, t.joint + 1);
        for (int j = 0; j < joints; ++j) {
            clipNodes.push_back(b.append("nodes", {{"name", "joint " + std::to_string(j)}}));
            sceneNodes.push_back(clipNodes.back());
        }
    }
    gltf::AnimationReport report;
    gltf::writeAnimations(b, asset.clips, clipNodes, &report);
    if (report.resampledChannels > 0 && options.notes) {
        char note[240];
        std::snprintf(note, sizeof note,
                      "%d rotation channel%s with spline keys written as LINEAR samples (%d keys -> %d), at most %.2g rad "
                      "from the spline (bound %g)",
                      report.resampledChannels, report.resampledChannels == 1 ? "" : "s", report.keysIn, report.keysOut,
                      report.maxRotationError, gltf::kRotationResampleBound);
        options.notes->push_back(note);
    }
    b.json["scene"] = 0;
    b.json["scenes"] = Json::array({{{"nodes", std::move(sceneNodes)}}});
    return b.finish(options.binary);
}

void writeGltf(const Asset& asset, const std::string& path, const GltfWriteOptions& options) {
    const std::vector<std::uint8_t> bytes = encodeGltf(asset, options);
    writeFileAtomically(path, [&](std::FILE* out) {
        if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), out) != bytes.size())
            throw std::runtime_error(path + ": write failed");
    });
}

}  // namespace marionette
