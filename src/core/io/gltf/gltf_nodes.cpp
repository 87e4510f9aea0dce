#include "core/io/gltf/gltf_nodes.hpp"

#include <Eigen/SVD>
#include <cmath>

namespace marionette::gltf {

namespace {

bool allFinite(const std::vector<double>& v) {
    for (double x : v)
        if (!std::isfinite(x) || std::abs(x) > 3.0e38) return false;
    return true;
}

// A column-major 4x4 matrix as translation, rotation and scale: the polar decomposition of
// its linear part (the nearest rotation, then the stretch along the rotated axes). Exact for
// any TRS; a matrix with shear gets the nearest TRS and a warning.
Transform decompose(const std::vector<double>& m, bool& exact) {
    Eigen::Matrix4d M;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) M(r, c) = m[std::size_t(c * 4 + r)];
    const Eigen::Matrix3d A = M.topLeftCorner<3, 3>();
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d U = svd.matrixU();
    const Eigen::Matrix3d V = svd.matrixV();
    Eigen::Matrix3d R = U * V.transpose();
    if (R.determinant() < 0) {
        U.col(2) = -U.col(2);  // a mirror: put it in the scale, on the smallest singular value
        R = U * V.transpose();
    }
    const Eigen::Matrix3d S = R.transpose() * A;
    Transform t;
    t.translation = M.block<3, 1>(0, 3).cast<float>();
    t.rotation = Quat(R.cast<float>()).normalized();
    t.scale = S.diagonal().cast<float>();
    const Eigen::Matrix3d back = R * S.diagonal().asDiagonal();
    const double size = std::max(1.0, A.norm());
    exact = (back - A).norm() <= 1e-5 * size && M.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1), 1e-9);
    return t;
}

}  // namespace

std::string nodeName(const Document& doc, int node) {
    const std::string& n = doc.model.nodes[std::size_t(node)].name;
    return n.empty() ? "node " + std::to_string(node) : n;
}

Affine NodeGraph::world(int node) const {
    Affine w = Affine::Identity();
    for (int n = node; n >= 0; n = parent[std::size_t(n)]) w = local[std::size_t(n)].matrix() * w;
    return w;
}

NodeGraph readNodeGraph(const Document& doc, std::vector<std::string>& warnings) {
    const tinygltf::Model& m = doc.model;
    const int n = static_cast<int>(m.nodes.size());
    NodeGraph g;
    g.parent.assign(std::size_t(n), -1);
    g.local.resize(std::size_t(n));
    for (int i = 0; i < n; ++i) {
        const tinygltf::Node& node = m.nodes[std::size_t(i)];
        const std::string at = pointer("nodes", i);
        for (std::size_t k = 0; k < node.children.size(); ++k) {
            const int c = node.children[k];
            const std::string cat = at + "/children/" + std::to_string(k);
            if (c < 0 || c >= n) fail(doc.source, cat, "node " + std::to_string(c) + " does not exist (the file has " + std::to_string(n) + ")");
            if (c == i) fail(doc.source, cat, "a node cannot be its own child");
            if (g.parent[std::size_t(c)] >= 0)
                fail(doc.source, cat, "node " + std::to_string(c) + " is already a child of node " +
                                          std::to_string(g.parent[std::size_t(c)]) + " (a node has one parent)");
            g.parent[std::size_t(c)] = i;
        }
        Transform& t = g.local[std::size_t(i)];
        if (!node.matrix.empty()) {
            if (node.matrix.size() != 16) fail(doc.source, at + "/matrix", "needs 16 numbers, has " + std::to_string(node.matrix.size()));
            if (!allFinite(node.matrix)) fail(doc.source, at + "/matrix", "holds a number that is not finite");
            bool exact = true;
            t = decompose(node.matrix, exact);
            if (!exact)
                warnings.push_back(doc.source + ": " + at + "/matrix: shear or projection, which a joint's translation, "
                                   "rotation and scale cannot hold: kept as its nearest rotation and scale");
            continue;
        }
        if (!node.translation.empty()) {
            if (node.translation.size() != 3 || !allFinite(node.translation))
                fail(doc.source, at + "/translation", "needs 3 finite numbers");
            t.translation = Vec3(float(node.translation[0]), float(node.translation[1]), float(node.translation[2]));
        }
        if (!node.rotation.empty()) {
            if (node.rotation.size() != 4 || !allFinite(node.rotation))
                fail(doc.source, at + "/rotation", "needs 4 finite numbers (x, y, z, w)");
            // Normalized in double: components above about 1.8e19 (finite floats) overflow a float norm.
            const Eigen::Quaterniond q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
            const double largest = q.coeffs().cwiseAbs().maxCoeff();
            if (!(largest > 0.0) || !((q.coeffs() / largest).norm() * largest > 1e-6))
                fail(doc.source, at + "/rotation", "is a zero quaternion, not a rotation");
            t.rotation = Quat((q.coeffs() / largest).normalized().cast<float>());
        }
        if (!node.scale.empty()) {
            if (node.scale.size() != 3 || !allFinite(node.scale)) fail(doc.source, at + "/scale", "needs 3 finite numbers");
            t.scale = Vec3(float(node.scale[0]), float(node.scale[1]), float(node.scale[2]));
        }
    }
    // One parent each leaves cycles as the only way for the hierarchy not to be a forest.
    for (int i = 0; i < n; ++i) {
        int steps = 0;
        for (int p = g.parent[std::size_t(i)]; p >= 0; p = g.parent[std::size_t(p)])
            if (++steps > n) fail(doc.source, pointer("nodes", i), "is its own ancestor: the children form a cycle");
    }

    std::vector<int> roots;
    const int scene = m.defaultScene >= 0 ? m.defaultScene : (m.scenes.empty() ? -1 : 0);
    if (scene >= int(m.scenes.size())) fail(doc.source, "/scene", "scene " + std::to_string(scene) + " does not exist");
    if (scene >= 0) {
        const auto& nodes = m.scenes[std::size_t(scene)].nodes;
        for (std::size_t k = 0; k < nodes.size(); ++k) {
            if (nodes[k] < 0 || nodes[k] >= n)
                fail(doc.source, pointer("scenes", scene) + "/nodes/" + std::to_string(k),
                     "node " + std::to_string(nodes[k]) + " does not exist");
            roots.push_back(nodes[k]);
        }
    } else {
        for (int i = 0; i < n; ++i)
            if (g.parent[std::size_t(i)] < 0) roots.push_back(i);
    }
    std::vector<char> seen(std::size_t(n), 0);
    std::vector<int> todo;
    for (int r : roots) {
        todo.push_back(r);
        while (!todo.empty()) {
            const int i = todo.back();
            todo.pop_back();
            if (seen[std::size_t(i)]) continue;  // a scene that lists a node and its ancestor
            seen[std::size_t(i)] = 1;
            g.sceneOrder.push_back(i);
            const auto& c = m.nodes[std::size_t(i)].children;
            for (auto it = c.rbegin(); it != c.rend(); ++it) todo.push_back(*it);
        }
    }
    return g;
}

}  // namespace marionette::gltf
