#include "render/scene_bounds.hpp"

namespace marionette::render {

namespace {
Bounds merge(const Bounds& a, const Bounds& b) { return {a.min.cwiseMin(b.min), a.max.cwiseMax(b.max)}; }

std::vector<Vec3> jointPositions(const AffineList& transforms) {
    std::vector<Vec3> points;
    points.reserve(transforms.size());
    for (const Affine& t : transforms) points.push_back(t.translation());
    return points;
}
}  // namespace

Bounds restBounds(PosedCharacter& posed) {
    const Character& c = posed.character();
    Bounds b;
    if (c.mesh.vertexCount() > 0) {
        b = boundsOf(c.mesh.positions);
    } else {
        AffineList bind(c.skeleton.size());
        for (int j = 0; j < c.skeleton.size(); ++j) bind[j] = c.skeleton.bindWorld(j);
        b = boundsOf(jointPositions(bind));
    }
    const Vec3 offset = posed.pose().rootOffset;
    return {b.min + offset, b.max + offset};
}

Bounds sceneBounds(const std::vector<PosedCharacter*>& characters) {
    Bounds all;
    bool first = true;
    for (PosedCharacter* c : characters) {
        const Bounds b = restBounds(*c);
        all = first ? b : merge(all, b);
        first = false;
    }
    return all;
}

Bounds posedBounds(PosedCharacter& posed) {
    Bounds joints = boundsOf(jointPositions(posed.jointToWorld()));
    if (posed.character().mesh.vertexCount() == 0) return joints;
    return merge(joints, boundsOf(posed.positions()));
}

}  // namespace marionette::render
