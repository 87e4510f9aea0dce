// Mesh IK as an interactive tool drives it (the viewer's mesh IK tool; tests drive it the
// same way): examples, handles made of vertex groups, a frozen set, and drags.
//
//   - The rest mesh is the reference of every feature; examples are deformed copies of it
//     (example_sources.hpp). With no example, the rest mesh is the only one: the solve is
//     then the linear one that keeps every triangle's rest shape (Poisson-like editing).
//   - The mesh "now" is where handles start from and where frozen vertices stay. A drag
//     moves it; setMesh replaces it (after an undo, the tool hands back what is shown).
//   - A handle is a group of vertices that moves together (a click makes a one-vertex
//     handle, a region drag a larger one). The other handles hold where they are.
//   - A drag: beginDrag(handle), then dragTo(offset) once a frame (a Gauss-Newton step or
//     two from the last weights, the factor reused), then endDrag (a few steps more).
// The feature space is rebuilt only when the examples change, the factor only when the
// handles, the frozen set or the mesh now change (at the next beginDrag).
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/meshik/meshik_solver.hpp"

namespace marionette::meshik {

class MeshIkSession {
public:
    MeshIkSession(std::vector<Vec3> rest, std::vector<Triangle> triangles);

    int vertexCount() const { return static_cast<int>(rest_.size()); }
    const std::vector<Vec3>& restPositions() const { return rest_; }
    const std::vector<Triangle>& triangles() const { return triangles_; }

    // ---- examples ------------------------------------------------------------------------
    // Throws std::invalid_argument when the example has another vertex count.
    void addExample(ExampleMesh example);
    void removeExample(int index);
    const std::vector<ExampleMesh>& examples() const { return examples_; }
    // The names of the space's examples (with none added: "rest"), as weights() orders them.
    std::vector<std::string> spaceNames() const;

    // ---- the mesh now ----------------------------------------------------------------------
    const std::vector<Vec3>& mesh() const { return mesh_; }
    void setMesh(std::span<const Vec3> positions);

    // ---- handles and the frozen set ------------------------------------------------------------
    const std::vector<std::vector<int>>& handles() const { return handles_; }
    // Adds a handle of `vertices` (ignoring duplicates); they leave any other handle and the
    // frozen set. Returns its index, or -1 for an empty group.
    int addHandle(std::vector<int> vertices);
    void clearHandles();
    // The handle that holds `vertex`, or -1.
    int handleOf(int vertex) const;
    // Freezing takes the vertices out of the handles; unfreezing leaves them free.
    void freeze(std::span<const int> vertices);
    void unfreeze(std::span<const int> vertices);
    void unfreezeAll();
    bool frozen(int vertex) const { return frozen_[vertex] != 0; }
    int frozenCount() const { return frozenCount_; }

    // ---- drags -------------------------------------------------------------------------------
    void beginDrag(int handle);
    // The dragged handle's vertices at their positions at beginDrag plus `offset`.
    SolveReport dragTo(const Vec3& offset, int iterations = 1);
    SolveReport endDrag(int iterations = 8);
    bool dragging() const { return dragged_ >= 0; }
    int draggedHandle() const { return dragged_; }

    // The blending weights of the last solve, one per spaceNames() entry (empty before the first drag).
    std::vector<double> weights() const;
    const SolveReport& lastReport() const { return report_; }
    // How many times the feature space was built and the normal matrix factored.
    int spaceBuilds() const { return spaceBuilds_; }
    int factorizations() const { return solver_ ? solver_->factorizations() : 0; }

private:
    void prepare();  // the space, the solver and the factor, as the examples and pins now are

    std::vector<Vec3> rest_;
    std::vector<Triangle> triangles_;
    std::vector<ExampleMesh> examples_;
    std::vector<Vec3> mesh_;
    std::vector<std::vector<int>> handles_;
    std::vector<char> frozen_;
    int frozenCount_ = 0;

    std::unique_ptr<MeshIkSolver> solver_;
    bool spaceStale_ = true, pinsStale_ = true, coldStart_ = true;
    int spaceBuilds_ = 0;
    std::vector<int> pinnedHandles_;  // the handles' vertices, flattened, as the solver has them
    std::vector<Vec3> targets_, dragStart_;
    std::vector<int> draggedSlots_;  // where the dragged handle's vertices are in targets_
    int dragged_ = -1;
    SolveReport report_;
};

}  // namespace marionette::meshik
