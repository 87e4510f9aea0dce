#include "core/io/gltf/gltf_meshes.hpp"

#include <algorithm>
#include <cmath>

#include "core/io/gltf/gltf_materials.hpp"

namespace marionette::gltf {

namespace {

std::string primitivePointer(int mesh, int p) { return pointer("meshes", mesh) + "/primitives/" + std::to_string(p); }

int attribute(const tinygltf::Primitive& prim, const std::string& name) {
    const auto it = prim.attributes.find(name);
    return it == prim.attributes.end() ? -1 : it->second;
}

// Triangle lists from the primitive's indices (or 0..count-1 without them), by its mode.
// Strips alternate their winding as the spec says; degenerate triangles (a strip's
// restarts) are dropped.
void appendTriangles(const std::vector<std::uint32_t>& idx, int mode, std::uint32_t base, std::vector<Triangle>& out) {
    auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        if (a == b || b == c || a == c) return;
        out.push_back({base + a, base + b, base + c});
    };
    const std::size_t n = idx.size();
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        for (std::size_t i = 0; i + 2 < n; i += 3) add(idx[i], idx[i + 1], idx[i + 2]);
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        for (std::size_t i = 0; i + 2 < n; ++i) {
            if (i % 2 == 0) add(idx[i], idx[i + 1], idx[i + 2]);
            else add(idx[i + 1], idx[i], idx[i + 2]);
        }
    } else {  // fan
        for (std::size_t i = 1; i + 1 < n; ++i) add(idx[i], idx[i + 1], idx[0]);
    }
}

}  // namespace

void MeshAssembler::addSkinnedNode(int node, int skinJoints) { addNode(node, nullptr, skinJoints, 0); }

void MeshAssembler::addRigidNode(int node, const Affine& placement, std::uint32_t joint) { addNode(node, &placement, 0, joint); }

void MeshAssembler::addNode(int node, const Affine* placement, int skinJoints, std::uint32_t rigidJoint) {
    const tinygltf::Model& m = doc_.model;
    const int meshIndex = m.nodes[std::size_t(node)].mesh;
    if (meshIndex < 0 || meshIndex >= int(m.meshes.size()))
        fail(doc_.source, pointer("nodes", node) + "/mesh", "mesh " + std::to_string(meshIndex) + " does not exist");
    const tinygltf::Mesh& mesh = m.meshes[std::size_t(meshIndex)];
    Mesh& out = out_.mesh;
    // Vertex blocks already read for this node, by the accessors they came from.
    std::map<std::vector<int>, std::uint32_t> shared;

    for (int p = 0; p < int(mesh.primitives.size()); ++p) {
        const tinygltf::Primitive& prim = mesh.primitives[std::size_t(p)];
        const std::string at = primitivePointer(meshIndex, p);
        if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
            prim.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
            ++skipped_;
            continue;
        }
        ++primitives_;
        if (prim.material < -1 || prim.material >= int(m.materials.size()))
            fail(doc_.source, at + "/material", "material " + std::to_string(prim.material) + " does not exist");
        const int position = attribute(prim, "POSITION");
        if (position < 0) fail(doc_.source, at + "/attributes", "a primitive needs POSITION");
        const int uvSet = baseColorUvSet(doc_, prim.material);
        const int texcoord = attribute(prim, "TEXCOORD_" + std::to_string(uvSet));

        std::vector<int> key{position, texcoord};
        for (int k = 0; placement == nullptr; ++k) {
            const int j = attribute(prim, "JOINTS_" + std::to_string(k)), w = attribute(prim, "WEIGHTS_" + std::to_string(k));
            if (j < 0 && w < 0) break;
            key.push_back(j);
            key.push_back(w);
        }

        AccessorUse positionUse;
        positionUse.where = at + "/attributes/POSITION";
        positionUse.type = TINYGLTF_TYPE_VEC3;
        const std::size_t vertices = accessors_.count(position, positionUse);
        auto reuse = shared.find(key);
        const bool fresh = reuse == shared.end();
        const auto base = fresh ? static_cast<std::uint32_t>(out.positions.size()) : reuse->second;
        if (fresh) {
            if (out.positions.size() + vertices > std::size_t(1) << 31)
                fail(doc_.source, at, "more than 2^31 vertices in all");
            shared.emplace(key, base);
            accessors_.readFloats(position, positionUse, scratch_);
            const std::size_t first = out.positions.size();
            out.positions.resize(first + vertices);
            for (std::size_t v = 0; v < vertices; ++v) {
                Vec3 pos(scratch_[3 * v], scratch_[3 * v + 1], scratch_[3 * v + 2]);
                if (!pos.allFinite() || pos.cwiseAbs().maxCoeff() > 1e30f)
                    fail(doc_.source, pointer("accessors", position), "vertex " + std::to_string(v) + "'s position is not finite");
                out.positions[first + v] = placement ? Vec3(*placement * pos) : pos;
            }
            // Texture coordinates: all vertices get some once any primitive has them.
            if (texcoord >= 0 && out.uvs.size() < first) out.uvs.resize(first, Vec2::Zero());
            if (texcoord >= 0) {
                AccessorUse uvUse;
                uvUse.where = at + "/attributes/TEXCOORD_" + std::to_string(uvSet);
                uvUse.type = TINYGLTF_TYPE_VEC2;
                uvUse.allowUnsignedInt = uvUse.allowSigned = false;
                accessors_.readFloats(texcoord, uvUse, scratch_);
                if (scratch_.size() != 2 * vertices)
                    fail(doc_.source, pointer("accessors", texcoord),
                         "has " + std::to_string(scratch_.size() / 2) + " elements for the primitive's " + std::to_string(vertices) + " vertices");
                out.uvs.resize(first + vertices);
                // glTF's texture origin is the image's top left; Marionette's v points up.
                for (std::size_t v = 0; v < vertices; ++v) out.uvs[first + v] = Vec2(scratch_[2 * v], 1.0f - scratch_[2 * v + 1]);
            } else if (!out.uvs.empty()) {
                out.uvs.resize(first + vertices, Vec2::Zero());
            }
            if (placement) {
                for (std::size_t v = 0; v < vertices; ++v) {
                    out_.weights.joints.push_back(rigidJoint);
                    out_.weights.weights.push_back(1.0f);
                    out_.weights.offsets.push_back(static_cast<std::uint32_t>(out_.weights.joints.size()));
                }
            } else {
                addWeights(meshIndex, p, prim, vertices, skinJoints);
            }
        }

        std::vector<std::uint32_t>& idx = uscratch_;
        if (prim.indices >= 0) {
            AccessorUse indexUse;
            indexUse.where = at + "/indices";
            indexUse.type = TINYGLTF_TYPE_SCALAR;
            accessors_.readUints(prim.indices, indexUse, idx);
            for (std::size_t i = 0; i < idx.size(); ++i)
                if (idx[i] >= vertices)
                    fail(doc_.source, pointer("accessors", prim.indices),
                         "index " + std::to_string(idx[i]) + " (element " + std::to_string(i) + ") is past the " +
                             std::to_string(vertices) + " vertices of " + at);
        } else {
            idx.resize(vertices);
            for (std::size_t v = 0; v < vertices; ++v) idx[v] = static_cast<std::uint32_t>(v);
        }
        MeshPart part;
        part.name = (mesh.name.empty() ? "mesh " + std::to_string(meshIndex) : mesh.name) +
                    (mesh.primitives.size() > 1 ? " #" + std::to_string(p) : "");
        part.material = prim.material;
        part.firstTriangle = static_cast<std::uint32_t>(out.triangles.size());
        appendTriangles(idx, prim.mode, base, out.triangles);
        part.triangleCount = static_cast<std::uint32_t>(out.triangles.size()) - part.firstTriangle;
        out.parts.push_back(std::move(part));
    }
}

void MeshAssembler::addWeights(int meshIndex, int p, const tinygltf::Primitive& prim, std::size_t vertices, int skinJoints) {
    const std::string at = primitivePointer(meshIndex, p);
    // Every JOINTS_k / WEIGHTS_k pair, four influences each, gathered per vertex.
    struct Set {
        std::vector<std::uint32_t> joints;
        std::vector<float> weights;
        int jointsAccessor, weightsAccessor;
    };
    std::vector<Set> sets;
    for (int k = 0;; ++k) {
        const std::string jn = "JOINTS_" + std::to_string(k), wn = "WEIGHTS_" + std::to_string(k);
        const int j = attribute(prim, jn), w = attribute(prim, wn);
        if (j < 0 && w < 0) break;
        if (j < 0 || w < 0)
            fail(doc_.source, at + "/attributes", (j < 0 ? wn + " without " + jn : jn + " without " + wn));
        Set s{{}, {}, j, w};
        AccessorUse ju;
        ju.where = at + "/attributes/" + jn;
        ju.type = TINYGLTF_TYPE_VEC4;
        accessors_.readUints(j, ju, s.joints);
        AccessorUse wu;
        wu.where = at + "/attributes/" + wn;
        wu.type = TINYGLTF_TYPE_VEC4;
        wu.allowUnsignedInt = wu.allowSigned = false;
        const tinygltf::Accessor& wa = accessors_.get(w, wu);
        if (wa.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !wa.normalized)
            fail(doc_.source, pointer("accessors", w), "integer weights must be normalized (" + wn + " of " + at + ")");
        accessors_.readFloats(w, wu, s.weights);
        if (s.joints.size() != 4 * vertices || s.weights.size() != 4 * vertices)
            fail(doc_.source, at + "/attributes/" + (s.joints.size() != 4 * vertices ? jn : wn),
                 "its count differs from POSITION's " + std::to_string(vertices));
        sets.push_back(std::move(s));
    }
    if (sets.empty()) fail(doc_.source, at + "/attributes", "a skinned mesh's primitive needs JOINTS_0 and WEIGHTS_0");

    SkinWeights& w = out_.weights;
    std::vector<std::pair<std::uint32_t, float>> row;
    for (std::size_t v = 0; v < vertices; ++v) {
        row.clear();
        for (const Set& s : sets)
            for (int c = 0; c < 4; ++c) {
                const float weight = s.weights[4 * v + std::size_t(c)];
                const std::uint32_t joint = s.joints[4 * v + std::size_t(c)];
                if (weight == 0.0f) continue;  // an unused slot: its joint index means nothing
                if (!std::isfinite(weight) || weight < 0.0f)
                    fail(doc_.source, pointer("accessors", s.weightsAccessor),
                         "vertex " + std::to_string(v) + " has weight " + (std::isnan(weight) ? std::string("NaN") : std::to_string(weight)) +
                             " (weights are finite and not negative)");
                if (joint >= std::uint32_t(skinJoints))
                    fail(doc_.source, pointer("accessors", s.jointsAccessor),
                         "vertex " + std::to_string(v) + " names joint " + std::to_string(joint) + ", but the skin has " +
                             std::to_string(skinJoints) + " joints (0.." + std::to_string(skinJoints - 1) + ")");
                auto same = std::find_if(row.begin(), row.end(), [&](const auto& e) { return e.first == joint; });
                if (same != row.end()) same->second += weight;  // a joint named twice: its weights add up
                else row.emplace_back(joint, weight);
            }
        std::sort(row.begin(), row.end());
        for (const auto& [joint, weight] : row) {
            w.joints.push_back(joint);
            w.weights.push_back(weight);
        }
        w.offsets.push_back(static_cast<std::uint32_t>(w.joints.size()));
    }
}

}  // namespace marionette::gltf
