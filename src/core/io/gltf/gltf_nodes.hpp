// The node hierarchy of a glTF file: each node's parent and local transform, and the order
// in which the displayed scene visits them. Internal to io/gltf/.
#pragma once

#include <string>
#include <vector>

#include "core/io/gltf/gltf_document.hpp"
#include "core/math.hpp"

namespace marionette::gltf {

struct NodeGraph {
    std::vector<int> parent;        // per node; -1 for a root
    std::vector<Transform> local;   // per node: its TRS, or its matrix decomposed into one
    // The nodes of the scene shown (the file's `scene`, else the first), depth first from
    // its root nodes, children in order. Without scenes: every root node, in index order.
    std::vector<int> sceneOrder;

    Affine world(int node) const;   // the product of the local transforms from the root down
};

// Checks the hierarchy (children in range, one parent each, no cycles, sane transforms).
// Matrices with shear, which no TRS holds, add a warning.
NodeGraph readNodeGraph(const Document& doc, std::vector<std::string>& warnings);

// "Hips", or "node 7" for a node without a name.
std::string nodeName(const Document& doc, int node);

}  // namespace marionette::gltf
