#include "core/meshik/meshik_session.hpp"

#include <algorithm>
#include <cassert>
#include <stdexcept>

namespace marionette::meshik {

MeshIkSession::MeshIkSession(std::vector<Vec3> rest, std::vector<Triangle> triangles)
    : rest_(std::move(rest)), triangles_(std::move(triangles)), mesh_(rest_), frozen_(rest_.size(), 0) {}

void MeshIkSession::addExample(ExampleMesh example) {
    if (example.positions.size() != rest_.size())
        throw std::invalid_argument(example.name + ": " + std::to_string(example.positions.size()) +
                                    " vertices, the mesh has " + std::to_string(rest_.size()));
    examples_.push_back(std::move(example));
    spaceStale_ = true;
}

void MeshIkSession::removeExample(int index) {
    examples_.erase(examples_.begin() + index);
    spaceStale_ = true;
}

std::vector<std::string> MeshIkSession::spaceNames() const {
    if (examples_.empty()) return {"rest"};
    std::vector<std::string> names;
    for (const ExampleMesh& e : examples_) names.push_back(e.name);
    return names;
}

void MeshIkSession::setMesh(std::span<const Vec3> positions) {
    assert(positions.size() == rest_.size());
    mesh_.assign(positions.begin(), positions.end());
    pinsStale_ = true;  // frozen vertices stay where the mesh now has them
}

int MeshIkSession::addHandle(std::vector<int> vertices) {
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    if (vertices.empty()) return -1;
    for (auto& h : handles_)
        h.erase(std::remove_if(h.begin(), h.end(),
                               [&](int v) { return std::binary_search(vertices.begin(), vertices.end(), v); }),
                h.end());
    handles_.erase(std::remove_if(handles_.begin(), handles_.end(), [](const auto& h) { return h.empty(); }),
                   handles_.end());
    unfreeze(vertices);
    handles_.push_back(std::move(vertices));
    pinsStale_ = true;
    return static_cast<int>(handles_.size()) - 1;
}

void MeshIkSession::clearHandles() {
    handles_.clear();
    pinsStale_ = true;
}

int MeshIkSession::handleOf(int vertex) const {
    for (std::size_t h = 0; h < handles_.size(); ++h)
        if (std::binary_search(handles_[h].begin(), handles_[h].end(), vertex)) return static_cast<int>(h);
    return -1;
}

void MeshIkSession::freeze(std::span<const int> vertices) {
    std::vector<int> sorted(vertices.begin(), vertices.end());
    std::sort(sorted.begin(), sorted.end());
    for (auto& h : handles_)
        h.erase(std::remove_if(h.begin(), h.end(),
                               [&](int v) { return std::binary_search(sorted.begin(), sorted.end(), v); }),
                h.end());
    handles_.erase(std::remove_if(handles_.begin(), handles_.end(), [](const auto& h) { return h.empty(); }),
                   handles_.end());
    for (int v : vertices) {
        frozenCount_ += frozen_[v] == 0;
        frozen_[v] = 1;
    }
    pinsStale_ = true;
}

void MeshIkSession::unfreeze(std::span<const int> vertices) {
    for (int v : vertices) {
        frozenCount_ -= frozen_[v] != 0;
        frozen_[v] = 0;
    }
    pinsStale_ = true;
}

void MeshIkSession::unfreezeAll() {
    std::fill(frozen_.begin(), frozen_.end(), 0);
    frozenCount_ = 0;
    pinsStale_ = true;
}

void MeshIkSession::prepare() {
    if (spaceStale_ || !solver_) {
        const std::vector<ExampleMesh> restOnly = {{"rest", rest_}};
        auto space = std::make_shared<const FeatureSpace>(rest_, triangles_, examples_.empty() ? restOnly : examples_);
        solver_ = std::make_unique<MeshIkSolver>(std::move(space));
        ++spaceBuilds_;
        spaceStale_ = false;
        pinsStale_ = true;
        coldStart_ = true;
    }
    if (pinsStale_) {
        pinnedHandles_.clear();
        for (const auto& h : handles_) pinnedHandles_.insert(pinnedHandles_.end(), h.begin(), h.end());
        std::vector<int> frozen;
        for (int v = 0; v < vertexCount(); ++v)
            if (frozen_[v]) frozen.push_back(v);
        solver_->setPositions(mesh_);
        solver_->setConstraints(pinnedHandles_, frozen);
        pinsStale_ = false;
    }
}

void MeshIkSession::beginDrag(int handle) {
    assert(handle >= 0 && handle < static_cast<int>(handles_.size()));
    prepare();
    targets_.clear();
    for (int v : pinnedHandles_) targets_.push_back(mesh_[v]);
    if (coldStart_) {
        solver_->startFromBestExample(targets_);  // the weights that best explain the mesh now
        coldStart_ = false;
    }
    dragged_ = handle;
    draggedSlots_.clear();
    int slot = 0;
    for (int h = 0; h < static_cast<int>(handles_.size()); ++h)
        for (std::size_t k = 0; k < handles_[h].size(); ++k, ++slot)
            if (h == handle) draggedSlots_.push_back(slot);
    dragStart_ = targets_;
}

SolveReport MeshIkSession::dragTo(const Vec3& offset, int iterations) {
    assert(dragging());
    for (int slot : draggedSlots_) targets_[slot] = dragStart_[slot] + offset;
    SolveOptions options;
    options.maxIterations = iterations;
    report_ = solver_->solve(targets_, options);
    mesh_ = solver_->positions();
    return report_;
}

SolveReport MeshIkSession::endDrag(int iterations) {
    assert(dragging());
    SolveOptions options;
    options.maxIterations = iterations;
    report_ = solver_->solve(targets_, options);
    mesh_ = solver_->positions();
    dragged_ = -1;
    return report_;
}

std::vector<double> MeshIkSession::weights() const {
    if (!solver_ || coldStart_) return {};
    return {solver_->weights().begin(), solver_->weights().end()};
}

}  // namespace marionette::meshik
