// Generalized cylinders: closed tubes swept along a chain of joints with a radius that
// varies along the way (the assignment's "build your own model" primitive). A tube is the
// building block of every built-in character.
//
// Each vertex is bound to the joint that owns the part of the chain it lies on (a segment
// from joint a to its child belongs to a), blended smoothly with the previous joint across
// a band around every interior joint, so the surface bends instead of tearing.
#pragma once

#include <functional>
#include <vector>

#include "core/rig/mesh.hpp"
#include "core/rig/skeleton.hpp"
#include "core/rig/skin_weights.hpp"

namespace marionette {

struct TubeSpec {
    // Joints the tube runs through, each the parent of the next. The tube starts
    // `startExtension` before the first joint (that part belongs to its parent, if any)
    // and ends at the last joint's position.
    std::vector<int> chain;
    float startExtension = 0.0f;
    // Trims the tube: it starts `startInset` after its start and ends `endInset` before the
    // last joint, so a rigid part (a lamp's arm) can stop short of the joint and leave room
    // for a hinge.
    float startInset = 0.0f, endInset = 0.0f;
    // Radius as a function of arc length s in [0, 1] over the whole tube; the ends are
    // closed with a pole, so a profile that falls towards 0 at s = 0 and 1 looks round.
    std::function<float(float s)> radius;
    // Cross-section scale along the tube's two side axes (an ellipse when they differ).
    std::function<Eigen::Vector2f(float s)> sectionScale = [](float) { return Eigen::Vector2f(1, 1); };
    // Half-width of the weight blend around each interior joint, as a fraction of the
    // shorter neighboring segment.
    float blend = 0.35f;
    int rings = 24;
    int sides = 16;
    // Preferred direction of the first side axis (projected off the tube's direction).
    Vec3 sideHint = Vec3::UnitX();
};

// Accumulates tubes into one mesh and its weight rows. Each tube's texture coordinates run
// around it (u) and along it (v), per corner (Mesh::uvTriangles), with a seam along u = 0.
class CharacterBuilder {
public:
    explicit CharacterBuilder(const Skeleton& skeleton) : skeleton_(skeleton) {}
    void addTube(const TubeSpec& spec);
    Mesh& mesh() { return mesh_; }
    SkinWeights& weights() { return weights_; }

private:
    const Skeleton& skeleton_;
    Mesh mesh_;
    SkinWeights weights_;
};

// Piecewise-linear profile through (s, value) knots, smoothed with a cosine ease.
std::function<float(float)> profile(std::vector<std::pair<float, float>> knots);

}  // namespace marionette
