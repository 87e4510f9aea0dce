// A glTF skin as Marionette's skeleton and inverse binds. Internal to io/gltf/.
//
// Joint j < skin.joints.size() is the skin's joint j (the numbers JOINTS_n holds, and the
// order of pose files). After them come the nodes that are not joints but lie above or
// between them (an "Armature" node, a group): their transforms move the joints, so they
// are joints too, with no weight, in node order. When the joints hang under more than one
// root node, a joint named "scene root" with the identity transform joins them last.
#pragma once

#include <string>
#include <vector>

#include "core/io/gltf/gltf_accessors.hpp"
#include "core/io/gltf/gltf_nodes.hpp"
#include "core/rig/skeleton.hpp"

namespace marionette::gltf {

struct SkinRig {
    Skeleton skeleton;
    AffineList inverseBinds;      // the skin's own (identity where it gives none); the rest's inverse for the added joints
    std::vector<int> jointOfNode; // per node: its joint, or -1
    int skinJoints = 0;           // joints 0 .. skinJoints-1 are the skin's
};

// Throws for a skin that names a node twice, a joint that does not exist, or bind matrices
// that are too few or not finite.
SkinRig buildSkinRig(const Document& doc, const NodeGraph& graph, const Accessors& accessors, int skin);

// A one-joint rig ("root", identity) for a file without skins: its meshes are rigid.
SkinRig rigidRig(const Document& doc);

}  // namespace marionette::gltf
