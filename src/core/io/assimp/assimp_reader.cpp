#include "core/io/assimp/assimp_reader.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/version.h>
#include <assimp/scene.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

#include "core/error.hpp"
#include "core/io/assimp/assimp_animations.hpp"
#include "core/io/assimp/assimp_axes.hpp"
#include "core/io/format_registry.hpp"
#include "core/io/image_file.hpp"

namespace marionette {

namespace {

Affine toAffine(const aiMatrix4x4& m) {
    Affine a;
    a.matrix() << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, 0, 0, 0, 1;
    return a;
}

// A node's local transform as translation, rotation and scale (Assimp's own decomposition).
Transform toTransform(const aiMatrix4x4& m) {
    aiVector3D s, t;
    aiQuaternion r;
    m.Decompose(s, r, t);
    Transform out;
    out.translation = Vec3(t.x, t.y, t.z);
    out.rotation = Quat(r.w, r.x, r.y, r.z).normalized();
    out.scale = Vec3(s.x, s.y, s.z);
    return out;
}

std::string nameOf(const aiNode* n) { return n->mName.length ? std::string(n->mName.C_Str()) : "node"; }

struct Reader {
    const aiScene& scene;
    std::string source;
    std::vector<std::string> warnings;
    std::vector<std::string> facts;

    // The node tree, flattened depth first.
    std::vector<const aiNode*> nodes;
    std::map<const aiNode*, int> indexOf;
    std::vector<int> parent;
    std::map<std::string, int> byName;  // the first node of each name

    void flatten() {
        std::vector<std::pair<const aiNode*, int>> todo{{scene.mRootNode, -1}};
        while (!todo.empty()) {
            const auto [n, p] = todo.back();
            todo.pop_back();
            if (indexOf.count(n)) continue;  // a malformed scene that shares a node
            indexOf[n] = int(nodes.size());
            nodes.push_back(n);
            parent.push_back(p);
            byName.emplace(nameOf(n), int(nodes.size()) - 1);
            for (unsigned c = n->mNumChildren; c-- > 0;) todo.emplace_back(n->mChildren[c], int(nodes.size()) - 1);
        }
    }

    Affine world(int node) const {
        Affine w = Affine::Identity();
        for (int n = node; n >= 0; n = parent[std::size_t(n)]) w = toAffine(nodes[std::size_t(n)]->mTransformation) * w;
        return w;
    }
};

std::shared_ptr<const TextureImage> loadTexture(const aiScene& scene, const std::string& dir, const aiString& path,
                                                const std::string& source, std::vector<std::string>& warnings) {
    const std::string p = path.C_Str();
    try {
        if (const aiTexture* t = scene.GetEmbeddedTexture(path.C_Str())) {
            if (t->mHeight == 0)
                return decodeImage({reinterpret_cast<const std::uint8_t*>(t->pcData), t->mWidth}, source + ": embedded " + p);
            auto image = std::make_shared<TextureImage>();
            image->source = source + ": embedded " + p;
            image->width = int(t->mWidth);
            image->height = int(t->mHeight);
            for (unsigned i = 0; i < t->mWidth * t->mHeight; ++i)
                image->rgba.insert(image->rgba.end(), {t->pcData[i].r, t->pcData[i].g, t->pcData[i].b, t->pcData[i].a});
            return image;
        }
        // A path as the authoring tool wrote it (Windows separators, absolute on another
        // machine): relative to the model, else its bare name beside the model.
        std::string portable = p;
        std::replace(portable.begin(), portable.end(), '\\', '/');
        std::filesystem::path file(portable);
        if (file.is_relative()) file = std::filesystem::path(dir) / file;
        if (!std::filesystem::exists(file)) file = std::filesystem::path(dir) / std::filesystem::path(portable).filename();
        return readImageFile(file.string());
    } catch (const InputError& e) {
        warnings.push_back(std::string(e.what()) + " (the material shows its color only)");
        return nullptr;
    }
}

std::vector<Material> readMaterials(const aiScene& scene, const std::string& source, std::vector<std::string>& warnings,
                                    std::vector<int>& uvChannel) {
    const std::string dir = std::filesystem::path(source).parent_path().string();
    std::map<std::string, std::shared_ptr<const TextureImage>> images;
    std::vector<Material> out;
    for (unsigned i = 0; i < scene.mNumMaterials; ++i) {
        const aiMaterial& m = *scene.mMaterials[i];
        Material mat;
        aiString name;
        mat.name = m.Get(AI_MATKEY_NAME, name) == AI_SUCCESS && name.length ? name.C_Str() : "material " + std::to_string(i);
        aiColor4D color(1, 1, 1, 1);
        if (m.Get(AI_MATKEY_BASE_COLOR, color) == AI_SUCCESS || m.Get(AI_MATKEY_COLOR_DIFFUSE, color) == AI_SUCCESS)
            mat.baseColor = Vec4(std::clamp(color.r, 0.0f, 1.0f), std::clamp(color.g, 0.0f, 1.0f), std::clamp(color.b, 0.0f, 1.0f), 1.0f);
        aiString path;
        unsigned uv = 0;
        for (aiTextureType type : {aiTextureType_BASE_COLOR, aiTextureType_DIFFUSE}) {
            if (m.GetTexture(type, 0, &path, nullptr, &uv) != AI_SUCCESS) continue;
            auto found = images.find(path.C_Str());
            if (found == images.end()) found = images.emplace(path.C_Str(), loadTexture(scene, dir, path, source, warnings)).first;
            mat.baseColorTexture = found->second;
            mat.uvSet = int(uv);
            break;
        }
        uvChannel.push_back(int(uv));
        out.push_back(std::move(mat));
    }
    return out;
}

}  // namespace

std::vector<std::string> assimpExtensions() {
    // Formats another reader owns (course OBJ, glTF; BVH and scene files belong to their own
    // readers), and names too generic to mean a 3D model.
    static const std::set<std::string> taken = {".obj", ".gltf", ".glb", ".bvh", ".json", ".txt", ".xml", ".keys", ".pose",
                                                ".skel", ".attach", ".mtl"};
    Assimp::Importer importer;
    std::string list;
    importer.GetExtensionList(list);  // "*.3ds;*.obj;..."
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start < list.size()) {
        std::size_t end = list.find(';', start);
        if (end == std::string::npos) end = list.size();
        std::string e = list.substr(start, end - start);
        start = end + 1;
        if (e.rfind("*", 0) == 0) e.erase(0, 1);
        std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        // A two-part name (Ogre's .mesh.xml) cannot be told by its last extension: left out.
        if (e.size() > 1 && e[0] == '.' && e.find('.', 1) == std::string::npos && !taken.count(e)) out.push_back(e);
    }
    return out;
}

Asset readAssimp(const AssetSpec& spec) {
    const std::string& path = spec.model;
    {
        std::error_code ec;
        if (std::filesystem::is_directory(path, ec)) throw InputError(path, 0, "is a directory, not a file");
        if (!std::filesystem::exists(path, ec)) throw InputError(path, 0, "cannot open file");
    }
    Assimp::Importer importer;
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const aiScene* scene = importer.ReadFile(
        path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType | aiProcess_ValidateDataStructure);
    if (!scene || !scene->mRootNode) throw InputError(path, 0, std::string("Assimp: ") + importer.GetErrorString());
    if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) throw InputError(path, 0, "Assimp: the scene is incomplete");
    return readAssimpScene(*scene, spec);
}

Asset readAssimpScene(const aiScene& sceneRef, const AssetSpec& spec) {
    const std::string& path = spec.model;
    const aiScene* scene = &sceneRef;
    if (!scene->mRootNode) throw InputError(path, 0, "the scene has no root node");
    Reader r{*scene, path, {}, {}, {}, {}, {}, {}};
    r.flatten();
    const int nodeCount = int(r.nodes.size());
    std::string format = lowerExtension(path);
    if (!format.empty()) format.erase(0, 1);
    const assimp::SourceAxes axes = assimp::sourceAxes(*scene, format);

    // Which nodes are bones, and each bone's offset matrix (from the first mesh that has it).
    std::vector<char> isBone(std::size_t(nodeCount), 0), inSkeleton(std::size_t(nodeCount), 0);
    std::map<int, Affine, std::less<int>, Eigen::aligned_allocator<std::pair<const int, Affine>>> offsetOf;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh& mesh = *scene->mMeshes[m];
        for (unsigned b = 0; b < mesh.mNumBones; ++b) {
            const aiBone& bone = *mesh.mBones[b];
            const auto found = r.byName.find(bone.mName.C_Str());
            if (found == r.byName.end())
                throw InputError(path, 0, std::string("bone '") + bone.mName.C_Str() + "' of mesh '" + mesh.mName.C_Str() +
                                              "' names no node of the scene");
            isBone[std::size_t(found->second)] = 1;
            offsetOf.emplace(found->second, toAffine(bone.mOffsetMatrix));
        }
    }
    const bool skinned = !offsetOf.empty();
    // The skeleton: the bones, everything above them, and the mesh-less nodes below them.
    for (int n = 0; n < nodeCount; ++n) {
        if (!isBone[std::size_t(n)]) continue;
        for (int p = n; p >= 0 && !inSkeleton[std::size_t(p)]; p = r.parent[std::size_t(p)]) inSkeleton[std::size_t(p)] = 1;
    }
    for (int n = 0; n < nodeCount; ++n) {
        const int p = r.parent[std::size_t(n)];
        if (p >= 0 && inSkeleton[std::size_t(p)] && !isBone[std::size_t(n)] && r.nodes[std::size_t(n)]->mNumMeshes == 0 &&
            (isBone[std::size_t(p)] || inSkeleton[std::size_t(p)] == 2))
            inSkeleton[std::size_t(n)] = 2;  // an end marker under a bone
    }
    if (!skinned) inSkeleton[0] = 1;  // no bones: one root joint, the scene's root node

    std::vector<int> jointOfNode(std::size_t(nodeCount), -1);
    std::vector<Joint> joints;
    std::vector<int> nodeOfJoint;
    for (int n = 0; n < nodeCount; ++n) {
        if (!inSkeleton[std::size_t(n)]) continue;
        jointOfNode[std::size_t(n)] = int(joints.size());
        Joint j;
        j.name = nameOf(r.nodes[std::size_t(n)]);
        j.rest = skinned ? toTransform(r.nodes[std::size_t(n)]->mTransformation) : Transform{};
        j.parent = r.parent[std::size_t(n)] >= 0 ? jointOfNode[std::size_t(r.parent[std::size_t(n)])] : -1;
        joints.push_back(std::move(j));
        nodeOfJoint.push_back(n);
    }
    // The root's rest is in the file's units and axes: put the conversion to glTF's in front
    // of it (and of its animation keys, below); a mirroring conversion gets a root of its own.
    const Mat3 conversion = axes.toGltf.linear();
    const bool mirrored = conversion.determinant() < 0;
    const float unit = std::cbrt(std::abs(conversion.determinant()));
    const Quat axisRotation(mirrored ? Mat3(conversion * Vec3(-1, 1, 1).asDiagonal() / unit) : Mat3(conversion / unit));
    auto convert = [&](Transform t) {
        t.translation = conversion * t.translation;
        t.rotation = (axisRotation * t.rotation).normalized();
        t.scale *= unit;
        return t;
    };
    if (mirrored) {
        Joint top;
        top.name = "axes and units";
        top.rest.rotation = axisRotation;
        top.rest.scale = Vec3(-unit, unit, unit);
        for (Joint& j : joints)
            if (j.parent < 0) j.parent = int(joints.size());
        joints.push_back(top);
        nodeOfJoint.push_back(-1);
    } else if (!axes.toGltf.matrix().isIdentity()) {
        joints[0].rest = convert(joints[0].rest);
    }

    auto c = std::make_shared<Character>();
    c->name = std::filesystem::path(path).stem().string();
    c->sources = {path, path, path};
    c->skeleton = Skeleton::fromJoints(std::move(joints), path);
    const Skeleton& s = c->skeleton;
    c->inverseBinds.resize(std::size_t(s.size()));
    for (int j = 0; j < s.size(); ++j) {
        const int n = nodeOfJoint[std::size_t(j)];
        const auto found = n >= 0 ? offsetOf.find(n) : offsetOf.end();
        c->inverseBinds[std::size_t(j)] = found != offsetOf.end() ? found->second : Affine(s.restWorld(j).inverse());
    }
    std::vector<int> uvChannel;
    c->materials = readMaterials(*scene, path, r.warnings, uvChannel);

    // Meshes in node order. Skinned: bind space, weights from the bones. Rigid: placed where
    // the scene puts them and bound to the nearest joint above (the root when none).
    std::set<unsigned> skinnedDone;
    int rigidMeshes = 0, meshCount = 0;
    bool anyUvs = false;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) anyUvs |= scene->mMeshes[m]->HasTextureCoords(0);
    Mesh& out = c->mesh;
    for (int n = 0; n < nodeCount; ++n) {
        const aiNode* node = r.nodes[std::size_t(n)];
        for (unsigned k = 0; k < node->mNumMeshes; ++k) {
            const unsigned mi = node->mMeshes[k];
            if (mi >= scene->mNumMeshes) throw InputError(path, 0, "node '" + nameOf(node) + "' names a mesh that does not exist");
            const aiMesh& mesh = *scene->mMeshes[mi];
            if (!(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
            const bool bones = mesh.mNumBones > 0;
            if (bones && !skinnedDone.insert(mi).second) continue;  // one skinned mesh, however many nodes show it
            ++meshCount;
            const auto base = std::uint32_t(out.positions.size());
            // Skinned: the mesh's bind may differ from the character's binds (the first mesh's)
            // by one transform X = B_j * offset_j; rigid: bound to joint J as B_J * world(node).
            Affine place = Affine::Identity();
            std::uint32_t rigidJoint = 0;
            if (bones) {
                const aiBone& first = *mesh.mBones[0];
                const int j0 = jointOfNode[std::size_t(r.byName.at(first.mName.C_Str()))];
                place = c->inverseBinds[std::size_t(j0)].inverse() * toAffine(first.mOffsetMatrix);
                for (unsigned b = 1; b < mesh.mNumBones; ++b) {
                    const int j = jointOfNode[std::size_t(r.byName.at(mesh.mBones[b]->mName.C_Str()))];
                    const Affine x = c->inverseBinds[std::size_t(j)].inverse() * toAffine(mesh.mBones[b]->mOffsetMatrix);
                    if (!x.matrix().isApprox(place.matrix(), 1e-3f)) {
                        r.warnings.push_back(path + ": mesh '" + std::string(mesh.mName.C_Str()) +
                                             "' was bound in another pose than the other meshes; it may deform differently");
                        break;
                    }
                }
            } else {
                ++rigidMeshes;
                int joint = -1;
                for (int p = n; p >= 0 && joint < 0; p = r.parent[std::size_t(p)]) joint = jointOfNode[std::size_t(p)];
                rigidJoint = std::uint32_t(joint < 0 ? s.root() : joint);
                // Where the scene puts it (in glTF's axes and units), as seen from the joint's bind.
                Affine toGltf = Affine::Identity();
                toGltf.linear() = conversion;
                place = (s.restWorld(int(rigidJoint)) * c->inverseBinds[rigidJoint]).inverse() * toGltf * r.world(n);
            }
            for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
                const aiVector3D& p = mesh.mVertices[v];
                out.positions.push_back(place * Vec3(p.x, p.y, p.z));
            }
            if (anyUvs) {
                const unsigned set = mesh.mMaterialIndex < uvChannel.size() ? unsigned(uvChannel[mesh.mMaterialIndex]) : 0;
                const unsigned channel = set < AI_MAX_NUMBER_OF_TEXTURECOORDS && mesh.HasTextureCoords(set) ? set : 0;
                for (unsigned v = 0; v < mesh.mNumVertices; ++v)
                    out.uvs.push_back(mesh.HasTextureCoords(channel)
                                          ? Vec2(mesh.mTextureCoords[channel][v].x, mesh.mTextureCoords[channel][v].y)
                                          : Vec2::Zero());
            }
            MeshPart part;
            part.name = mesh.mName.length ? mesh.mName.C_Str() : "mesh " + std::to_string(mi);
            part.material = int(mesh.mMaterialIndex) < int(c->materials.size()) ? int(mesh.mMaterialIndex) : -1;
            part.firstTriangle = std::uint32_t(out.triangles.size());
            for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
                const aiFace& face = mesh.mFaces[f];
                if (face.mNumIndices != 3) continue;
                bool inRange = true;
                for (int q = 0; q < 3; ++q) inRange &= face.mIndices[q] < mesh.mNumVertices;
                if (!inRange) throw InputError(path, 0, "mesh '" + part.name + "' has a face with a vertex that does not exist");
                out.triangles.push_back({base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
            }
            part.triangleCount = std::uint32_t(out.triangles.size()) - part.firstTriangle;
            out.parts.push_back(part);

            std::vector<std::vector<std::pair<std::uint32_t, float>>> rows(mesh.mNumVertices);
            if (bones) {
                for (unsigned b = 0; b < mesh.mNumBones; ++b) {
                    const aiBone& bone = *mesh.mBones[b];
                    const auto j = std::uint32_t(jointOfNode[std::size_t(r.byName.at(bone.mName.C_Str()))]);
                    for (unsigned w = 0; w < bone.mNumWeights; ++w) {
                        const aiVertexWeight& vw = bone.mWeights[w];
                        if (vw.mVertexId >= mesh.mNumVertices)
                            throw InputError(path, 0, "bone '" + std::string(bone.mName.C_Str()) + "' weighs vertex " +
                                                          std::to_string(vw.mVertexId) + ", which mesh '" + part.name + "' does not have");
                        if (!std::isfinite(vw.mWeight) || vw.mWeight < 0)
                            throw InputError(path, 0, "bone '" + std::string(bone.mName.C_Str()) + "' gives vertex " +
                                                          std::to_string(vw.mVertexId) + " the weight " + std::to_string(vw.mWeight));
                        auto& row = rows[vw.mVertexId];
                        auto same = std::find_if(row.begin(), row.end(), [&](const auto& e) { return e.first == j; });
                        if (same != row.end()) same->second += vw.mWeight;
                        else row.emplace_back(j, vw.mWeight);
                    }
                }
            } else {
                for (auto& row : rows) row.emplace_back(rigidJoint, 1.0f);
            }
            for (const auto& row : rows) c->weights.addRow(row);
        }
    }
    const auto root = std::uint32_t(s.root());
    if (!spec.rawWeights && c->hasMesh()) {
        const NormalizeReport rep = normalizeRows(c->weights, root);
        if (rep.zeroRows > 0)
            r.warnings.push_back(path + ": " + std::to_string(rep.zeroRows) +
                                 " vertices of skinned meshes have no weight; they follow the root joint rigidly");
    }
    if (!c->hasMesh()) c->weights = SkinWeights();

    // Animations, on the joints by node name; the root's keys converted like its rest.
    assimp::RootConversion rootConversion;
    if (!mirrored && !axes.toGltf.matrix().isIdentity()) {
        rootConversion.joint = 0;
        rootConversion.linear = conversion;
        rootConversion.rotation = axisRotation;
        rootConversion.scale = unit;
    }
    auto jointOf = [&](const std::string& name) {
        const auto found = r.byName.find(name);
        return found == r.byName.end() ? assimp::kNoSuchNode : jointOfNode[std::size_t(found->second)];
    };
    std::vector<ClipPtr> clips = assimp::readAnimations(*scene, path, jointOf, rootConversion, format, r.warnings);
    c->warnings = r.warnings;
    validateCharacter(*c, path);

    Asset asset;
    asset.source = path;
    asset.clips = std::move(clips);

    auto& f = asset.facts;
    f.push_back("source: " + format + " read by Assimp " + std::to_string(aiGetVersionMajor()) + "." +
                std::to_string(aiGetVersionMinor()) + "." + std::to_string(aiGetVersionPatch()));
    f.push_back("units: " + axes.units);
    f.push_back("up axis: " + axes.upAxis);
    f.push_back("meshes: " + std::to_string(scene->mNumMeshes) + " (" + std::to_string(meshCount) + " loaded, " +
                std::to_string(rigidMeshes) + " of them rigid, bound to the joint above them)");
    f.push_back(std::string("skins: ") + (skinned ? "1 (every bone of every mesh)" : "0 (no bones: one rigid root joint)"));
    std::size_t textured = 0;
    for (const Material& m : c->materials) textured += m.baseColorTexture != nullptr;
    f.push_back("materials: " + std::to_string(c->materials.size()) + " (" + std::to_string(textured) + " with a texture)");
    std::string anims = "animations: " + std::to_string(asset.clips.size());
    for (std::size_t a = 0; a < asset.clips.size(); ++a) {
        char seconds[32];
        std::snprintf(seconds, sizeof seconds, "%.3g s", asset.clips[a]->duration);
        anims += (a ? "; " : " (") + asset.clips[a]->name + ", " + seconds + (a + 1 == asset.clips.size() ? ")" : "");
    }
    f.push_back(anims);
    asset.characters.push_back(std::move(c));
    return asset;
}

}  // namespace marionette
