// Hand-made glTF files for the tests, written by the tests themselves: JSON built here with
// the buffers as base64 data: URIs (or a .glb), and beside each file the truth it encodes:
// every node's transform and parent, every skin's joints and inverse binds, every vertex's
// influences. expectedSkinned() computes the skinned result from that truth in double
// precision, straight from the glTF spec's definition, independently of the reader.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/io/gltf/gltf_builder.hpp"
#include "core/math.hpp"

namespace testgltf {

using marionette::Vec2;
using marionette::Vec3;
using marionette::Vec4;
using Json = marionette::gltf::Json;

struct Node {
    std::string name;
    int parent = -1;
    Eigen::Matrix4d local = Eigen::Matrix4d::Identity();
};

struct Influence {
    int joint;    // index into the skin's joints
    double weight;
};

// The truth behind a test file.
struct Truth {
    std::vector<Node> nodes;
    std::vector<std::vector<int>> skinJoints;              // per skin: node indices
    std::vector<std::vector<Eigen::Matrix4d>> inverseBinds; // per skin
    // Per character (skin): its vertices in the convention's order, and their influences.
    std::vector<std::vector<Vec3>> positions;
    std::vector<std::vector<std::vector<Influence>>> influences;

    Eigen::Matrix4d world(int node) const;
    // The spec's skinning: sum_k w_k * world(joint_k) * IBM_k * v, with the given local
    // transforms for the nodes (local.empty(): each node's own).
    std::vector<Vec3> expectedSkinned(int skin, const std::vector<Eigen::Matrix4d>& local = {}) const;
};

struct File {
    Json json;
    std::vector<std::uint8_t> bin;
    Truth truth;

    std::string gltfText() const;                 // .gltf with the buffer as a data: URI
    std::vector<std::uint8_t> glbBytes() const;   // .glb
    // Writes `dir/name` (.gltf or .glb by the extension) and returns the path.
    std::string write(const std::string& dir, const std::string& name) const;
};

Eigen::Matrix4d trs(const Vec3& t, const Eigen::Quaterniond& r, const Vec3& s = Vec3::Ones());

// The richest file: one skin over a chain with rest rotations, under an "Armature" node
// that is not a joint, with a non-joint "Group" node between two joints; inverse binds of a
// bind pose that differs from the rest pose; two skinned mesh nodes listed in the scene in
// the opposite of their index order, one with a transform of its own (to be ignored); a
// float-weight primitive with 8 influences (JOINTS_0/1) and sparse positions, a triangle
// strip with normalized unsigned byte weights, a fan with normalized unsigned short
// weights; a textured material reading TEXCOORD_1; and an animation with LINEAR, STEP and
// CUBICSPLINE samplers.
File richCharacter();
// Two skins over one hierarchy: the first with a mesh, the second (its own joints) none.
File twoSkins();
// Nodes given by matrices, a skin without inverse bind matrices (identity), one mesh.
File matrixNodes();
// A mesh without a skin under a transformed node: one rigid character.
File staticMesh();
// Two primitives sharing their vertex accessors, with different materials.
File sharedAccessors();
// A 4x4 texture of four colored quadrants on a quad whose UVs span it: for pixel tests.
// Colors top-left red, top-right green, bottom-left blue, bottom-right white.
File texturedQuad();

}  // namespace testgltf
