#include "core/scene/scene_bounds.hpp"

namespace marionette {

namespace {

// The bounds of `points` moved by `m` (the corners of their box, transformed).
Bounds transformed(const Bounds& b, const Affine& m) {
    Bounds out{m * b.min, m * b.min};
    for (int corner = 1; corner < 8; ++corner) {
        const Vec3 p(corner & 1 ? b.max.x() : b.min.x(), corner & 2 ? b.max.y() : b.min.y(),
                     corner & 4 ? b.max.z() : b.min.z());
        const Vec3 q = m * p;
        out.min = out.min.cwiseMin(q);
        out.max = out.max.cwiseMax(q);
    }
    return out;
}

Bounds jointBounds(const AffineList& transforms) {
    std::vector<Vec3> points;
    points.reserve(transforms.size());
    for (const Affine& t : transforms) points.push_back(t.translation());
    return boundsOf(points);
}

template <class F>
Bounds unionOver(const Scene& scene, F&& boundsOfInstance) {
    Bounds all;
    bool first = true;
    for (const Instance& i : scene.instances) {
        if (!i.visible) continue;
        const Bounds b = boundsOfInstance(i);
        all = first ? b : merge(all, b);
        first = false;
    }
    return all;
}

}  // namespace

Bounds merge(const Bounds& a, const Bounds& b) { return {a.min.cwiseMin(b.min), a.max.cwiseMax(b.max)}; }

Bounds restBounds(const Instance& instance) {
    const Character& c = instance.character();
    // Made once per character and shared by its instances: a scene of 100 asks every frame.
    const auto local = c.derived.get<Bounds>("rest bounds", [&] {
        return std::make_shared<const Bounds>(c.hasMesh() ? boundsOf(c.mesh.positions) : jointBounds(c.skeleton.restWorlds()));
    });
    return transformed(*local, instance.worldMatrix());
}

Bounds posedBounds(const Instance& instance) {
    Bounds local = jointBounds(instance.jointWorld());
    if (instance.character().hasMesh()) local = merge(local, boundsOf(instance.positions()));
    return transformed(local, instance.worldMatrix());
}

Bounds reachBounds(const Instance& instance) {
    return merge(restBounds(instance), transformed(jointBounds(instance.jointWorld()), instance.worldMatrix()));
}

Bounds sceneRestBounds(const Scene& scene) { return unionOver(scene, restBounds); }
Bounds sceneReachBounds(const Scene& scene) { return unionOver(scene, reachBounds); }
Bounds scenePosedBounds(const Scene& scene) { return unionOver(scene, posedBounds); }

}  // namespace marionette
