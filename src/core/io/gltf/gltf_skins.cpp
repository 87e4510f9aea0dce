#include "core/io/gltf/gltf_skins.hpp"

#include <algorithm>
#include <cmath>

namespace marionette::gltf {

SkinRig buildSkinRig(const Document& doc, const NodeGraph& graph, const Accessors& accessors, int skinIndex) {
    const tinygltf::Model& m = doc.model;
    const tinygltf::Skin& skin = m.skins[std::size_t(skinIndex)];
    const std::string at = pointer("skins", skinIndex);
    const int nodes = static_cast<int>(m.nodes.size());
    if (skin.joints.empty()) fail(doc.source, at + "/joints", "a skin needs at least one joint");

    SkinRig rig;
    rig.jointOfNode.assign(std::size_t(nodes), -1);
    std::vector<int> nodeOfJoint;
    for (std::size_t k = 0; k < skin.joints.size(); ++k) {
        const int node = skin.joints[k];
        const std::string jat = at + "/joints/" + std::to_string(k);
        if (node < 0 || node >= nodes)
            fail(doc.source, jat, "node " + std::to_string(node) + " does not exist (the file has " + std::to_string(nodes) + ")");
        if (rig.jointOfNode[std::size_t(node)] >= 0)
            fail(doc.source, jat, "node " + std::to_string(node) + " is already joint " +
                                      std::to_string(rig.jointOfNode[std::size_t(node)]) + " of this skin (a skin names each node once)");
        rig.jointOfNode[std::size_t(node)] = static_cast<int>(k);
        nodeOfJoint.push_back(node);
    }
    rig.skinJoints = static_cast<int>(nodeOfJoint.size());

    // The nodes above the joints, which move them: joints too, after the skin's, in node order.
    // Walking up stops at a node already taken: everything above it is taken (or will be).
    std::vector<int> extra;
    std::vector<char> taken(std::size_t(nodes), 0);
    for (int node : nodeOfJoint) taken[std::size_t(node)] = 1;
    for (int node : nodeOfJoint)
        for (int p = graph.parent[std::size_t(node)]; p >= 0 && !taken[std::size_t(p)]; p = graph.parent[std::size_t(p)]) {
            taken[std::size_t(p)] = 1;
            extra.push_back(p);
        }
    std::sort(extra.begin(), extra.end());
    for (int node : extra) {
        rig.jointOfNode[std::size_t(node)] = static_cast<int>(nodeOfJoint.size());
        nodeOfJoint.push_back(node);
    }

    std::vector<Joint> joints(nodeOfJoint.size());
    int tops = 0;
    for (std::size_t j = 0; j < joints.size(); ++j) {
        const int node = nodeOfJoint[j];
        joints[j].name = nodeName(doc, node);
        joints[j].rest = graph.local[std::size_t(node)];
        const int p = graph.parent[std::size_t(node)];
        joints[j].parent = p >= 0 ? rig.jointOfNode[std::size_t(p)] : -1;
        tops += joints[j].parent < 0;
    }
    if (tops > 1) {  // two trees side by side in the scene: one root above both
        const int root = static_cast<int>(joints.size());
        for (Joint& j : joints)
            if (j.parent < 0) j.parent = root;
        Joint sceneRoot;
        sceneRoot.name = "scene root";
        joints.push_back(sceneRoot);
    }
    rig.skeleton = Skeleton::fromJoints(std::move(joints), doc.source);

    rig.inverseBinds = AffineList(std::size_t(rig.skeleton.size()), Affine::Identity());
    for (int j = rig.skinJoints; j < rig.skeleton.size(); ++j) rig.inverseBinds[std::size_t(j)] = rig.skeleton.restWorld(j).inverse();
    if (skin.inverseBindMatrices >= 0) {
        AccessorUse use;
        use.where = at + "/inverseBindMatrices";
        use.type = TINYGLTF_TYPE_MAT4;
        use.allowUnsignedByte = use.allowUnsignedShort = use.allowUnsignedInt = use.allowSigned = false;
        std::vector<float> values;
        accessors.readFloats(skin.inverseBindMatrices, use, values);
        const std::size_t count = values.size() / 16;
        if (count < std::size_t(rig.skinJoints))
            fail(doc.source, pointer("accessors", skin.inverseBindMatrices),
                 std::to_string(count) + " inverse bind matrices for the " + std::to_string(rig.skinJoints) + " joints of " + at);
        for (int j = 0; j < rig.skinJoints; ++j) {
            Mat4 b;
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r) b(r, c) = values[std::size_t(j) * 16 + std::size_t(c) * 4 + std::size_t(r)];
            if (!b.allFinite() || b.cwiseAbs().maxCoeff() > 1e30f)
                fail(doc.source, pointer("accessors", skin.inverseBindMatrices),
                     "inverse bind matrix " + std::to_string(j) + " holds a number that is not finite");
            rig.inverseBinds[std::size_t(j)].matrix() = b;
        }
    }
    return rig;
}

SkinRig rigidRig(const Document& doc) {
    SkinRig rig;
    Joint root;
    root.name = "root";
    rig.skeleton = Skeleton::fromJoints({root}, doc.source);
    rig.inverseBinds = AffineList(1, Affine::Identity());
    rig.jointOfNode.assign(doc.model.nodes.size(), -1);
    rig.skinJoints = 1;
    return rig;
}

}  // namespace marionette::gltf
