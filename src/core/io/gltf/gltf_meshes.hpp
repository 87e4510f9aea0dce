// glTF mesh nodes appended to a character: every triangle primitive (strips and fans made
// into triangle lists; points and lines skipped), its positions, the texture coordinates
// its base color texture reads, and its weights from JOINTS_n / WEIGHTS_n for every n.
//
// Vertex order, fixed by the interchange issue: nodes in the order they are added (the
// reader adds them in scene order), each node's primitives in order, each primitive's
// vertices in accessor order. Primitives of one node that share all their vertex
// accessors share their vertices too (they differ only in indices and material).
// Internal to io/gltf/.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/io/gltf/gltf_accessors.hpp"
#include "core/rig/character.hpp"

namespace marionette::gltf {

class MeshAssembler {
public:
    MeshAssembler(const Document& doc, const Accessors& accessors, Character& out) : doc_(doc), accessors_(accessors), out_(out) {}

    // A skinned mesh node: its own transform is ignored (the spec's rule); JOINTS_n name
    // the skin's joints, of which there are `skinJoints`. Throws for a joint index out of
    // range or a weight that is negative or not finite (where its weight is not zero).
    void addSkinnedNode(int node, int skinJoints);
    // A mesh without a skin: placed by `placement`, every vertex bound to `joint`.
    void addRigidNode(int node, const Affine& placement, std::uint32_t joint);

    int primitives() const { return primitives_; }
    int skippedPrimitives() const { return skipped_; }  // points and lines

private:
    void addNode(int node, const Affine* placement, int skinJoints, std::uint32_t rigidJoint);
    void addWeights(int meshIndex, int p, const tinygltf::Primitive& prim, std::size_t vertices, int skinJoints);

    const Document& doc_;
    const Accessors& accessors_;
    Character& out_;
    int primitives_ = 0, skipped_ = 0;
    std::vector<float> scratch_;
    std::vector<std::uint32_t> uscratch_;
};

}  // namespace marionette::gltf
