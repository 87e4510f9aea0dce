#include "core/io/gltf/gltf_reader.hpp"

#include <filesystem>

#include "core/io/gltf/gltf_animations.hpp"
#include "core/io/gltf/gltf_materials.hpp"
#include "core/io/gltf/gltf_meshes.hpp"
#include "core/io/gltf/gltf_nodes.hpp"
#include "core/io/gltf/gltf_skins.hpp"

namespace marionette {

namespace {

using gltf::Document;

std::string plural(std::size_t n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

void finishCharacter(Character& c, const AssetSpec& spec, const std::string& source) {
    const auto root = static_cast<std::uint32_t>(c.skeleton.root());
    if (!spec.rawWeights && c.hasMesh()) {
        const NormalizeReport r = normalizeRows(c.weights, root);
        if (r.zeroRows > 0)
            c.warnings.push_back(source + ": " + plural(std::size_t(r.zeroRows), "vertex has", "vertices have") +
                                 " no weight (the first is vertex " + std::to_string(r.firstZeroRow) +
                                 "); they follow the root joint rigidly");
    }
    if (!c.hasMesh()) c.weights = SkinWeights();
    validateCharacter(c, source);
}

Asset readDocumentAsset(const Document& doc, const AssetSpec& spec) {
    const tinygltf::Model& m = doc.model;
    std::vector<std::string> warnings;
    const gltf::NodeGraph graph = gltf::readNodeGraph(doc, warnings);
    const gltf::Accessors accessors(doc);
    const std::vector<Material> materials = gltf::readMaterials(doc, warnings);
    const std::string stem = std::filesystem::path(doc.source).stem().string();

    Asset asset;
    asset.source = doc.source;
    std::vector<std::vector<int>> jointOfNode;  // per character
    int skippedPrimitives = 0, unskinnedMeshNodes = 0, meshNodes = 0;
    for (int node : graph.sceneOrder) {
        const tinygltf::Node& n = m.nodes[std::size_t(node)];
        if (n.mesh < 0) continue;
        ++meshNodes;
        if (n.skin < 0) ++unskinnedMeshNodes;
        if (n.skin >= int(m.skins.size()))
            gltf::fail(doc.source, gltf::pointer("nodes", node) + "/skin", "skin " + std::to_string(n.skin) + " does not exist");
    }

    for (int s = 0; s < int(m.skins.size()); ++s) {
        gltf::SkinRig rig = gltf::buildSkinRig(doc, graph, accessors, s);
        auto c = std::make_shared<Character>();
        const std::string& skinName = m.skins[std::size_t(s)].name;
        c->name = m.skins.size() == 1 ? stem : stem + " " + (skinName.empty() ? "skin " + std::to_string(s) : skinName);
        c->sources = {doc.source, doc.source, doc.source};
        c->skeleton = std::move(rig.skeleton);
        c->inverseBinds = std::move(rig.inverseBinds);
        c->materials = materials;
        c->warnings = warnings;
        gltf::MeshAssembler assembler(doc, accessors, *c);
        for (int node : graph.sceneOrder) {
            const tinygltf::Node& n = m.nodes[std::size_t(node)];
            if (n.mesh >= 0 && n.skin == s) assembler.addSkinnedNode(node, rig.skinJoints);
        }
        skippedPrimitives += assembler.skippedPrimitives();
        finishCharacter(*c, spec, doc.source);
        asset.characters.push_back(std::move(c));
        jointOfNode.push_back(std::move(rig.jointOfNode));
    }
    // A file without skins (a statue, a prop) is one rigid character, its meshes placed
    // where the scene puts them.
    if (m.skins.empty() && meshNodes > 0) {
        gltf::SkinRig rig = gltf::rigidRig(doc);
        auto c = std::make_shared<Character>();
        c->name = stem;
        c->sources = {doc.source, doc.source, doc.source};
        c->skeleton = std::move(rig.skeleton);
        c->inverseBinds = std::move(rig.inverseBinds);
        c->materials = materials;
        c->warnings = warnings;
        gltf::MeshAssembler assembler(doc, accessors, *c);
        for (int node : graph.sceneOrder)
            if (m.nodes[std::size_t(node)].mesh >= 0) assembler.addRigidNode(node, graph.world(node), 0);
        skippedPrimitives += assembler.skippedPrimitives();
        finishCharacter(*c, spec, doc.source);
        asset.characters.push_back(std::move(c));
        jointOfNode.push_back(rig.jointOfNode);
        unskinnedMeshNodes = 0;
    }

    gltf::ClipReport clipReport;
    const int clipCharacter = spec.skin < 0 ? 0 : spec.skin;
    if (clipCharacter < int(jointOfNode.size()))
        asset.clips = gltf::readClips(doc, accessors, jointOfNode[std::size_t(clipCharacter)], clipReport);

    // What `info` says about the file beyond the character.
    auto& f = asset.facts;
    const std::string generator = m.asset.generator.empty() ? "" : ", written by " + m.asset.generator;
    f.push_back(std::string("source: glTF ") + (m.asset.version.empty() ? "2.0" : m.asset.version) +
                (doc.binary ? " binary (.glb)" : " (.gltf)") + generator);
    f.push_back("units: meters; up axis: +Y (glTF's own convention, nothing converted)");
    std::size_t primitives = 0;
    for (const auto& mesh : m.meshes) primitives += mesh.primitives.size();
    f.push_back("meshes: " + std::to_string(m.meshes.size()) + " (" + plural(primitives, "primitive", "primitives") + "), " +
                plural(std::size_t(meshNodes), "mesh node", "mesh nodes") + " in the scene");
    std::string skins = "skins: " + std::to_string(m.skins.size());
    for (std::size_t s = 0; s < m.skins.size(); ++s)
        skins += (s ? ", " : " (") + std::to_string(s) + ": " + asset.characters[s]->name + ", " +
                 std::to_string(m.skins[s].joints.size()) + " joints" + (s + 1 == m.skins.size() ? ")" : "");
    f.push_back(skins);
    std::size_t textured = 0;
    for (const Material& mat : materials) textured += mat.baseColorTexture != nullptr;
    f.push_back("materials: " + std::to_string(materials.size()) + " (" + std::to_string(textured) +
                " with a base color texture), images: " + std::to_string(m.images.size()));
    std::string anims = "animations: " + std::to_string(m.animations.size());
    for (std::size_t a = 0; a < asset.clips.size(); ++a) {
        char seconds[32];
        std::snprintf(seconds, sizeof seconds, "%.3g s", asset.clips[a]->duration);
        anims += (a ? "; " : " (") + asset.clips[a]->name + ", " + seconds + ", " +
                 plural(asset.clips[a]->tracks.size(), "joint", "joints") + (a + 1 == asset.clips.size() ? ")" : "");
    }
    f.push_back(anims);
    if (unskinnedMeshNodes > 0)
        f.push_back("not loaded: " + plural(std::size_t(unskinnedMeshNodes), "mesh node", "mesh nodes") +
                    " without a skin (in a file with skins, only skinned meshes make the characters)");
    if (skippedPrimitives > 0)
        f.push_back("not loaded: " + plural(std::size_t(skippedPrimitives), "primitive", "primitives") + " of points or lines");
    if (clipReport.skippedChannels > 0)
        f.push_back("not loaded: " + plural(std::size_t(clipReport.skippedChannels), "animation channel", "animation channels") +
                    " on nodes outside the skeleton");
    if (clipReport.morphChannels > 0)
        f.push_back("not loaded: " + plural(std::size_t(clipReport.morphChannels), "morph target channel", "morph target channels"));
    return asset;
}

}  // namespace

Asset readGltf(const AssetSpec& spec) { return readDocumentAsset(gltf::readDocument(spec.model), spec); }

Asset parseGltf(std::span<const std::uint8_t> bytes, const std::string& source, const AssetSpec& spec) {
    return readDocumentAsset(gltf::parseDocument(bytes, source, "", false), spec);
}

}  // namespace marionette
