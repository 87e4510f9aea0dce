#include "core/scene/scene_layout.hpp"

#include <algorithm>

#include "core/scene/scene_bounds.hpp"

namespace marionette {

void arrangeSideBySide(Scene& scene) {
    if (scene.empty()) return;
    // Each instance's bounds as placed at the origin (its rotation and scale kept).
    std::vector<Bounds> bounds;
    float widths = 0, floor = 0;
    for (Instance& i : scene.instances) {
        i.placement.position = Vec3::Zero();
        bounds.push_back(restBounds(i));
        widths += bounds.back().max.x() - bounds.back().min.x();
        floor = bounds.size() == 1 ? bounds.back().min.y() : std::min(floor, bounds.back().min.y());
    }
    const float gap = 0.25f * widths / float(scene.size());
    float cursor = 0;
    for (int k = 0; k < scene.size(); ++k) {
        const Bounds& b = bounds[k];
        scene.instances[k].placement.position = Vec3(cursor - b.min.x(), floor - b.min.y(), -b.center().z());
        cursor += b.max.x() - b.min.x() + gap;
    }
    const float middle = 0.5f * (cursor - gap);
    for (Instance& i : scene.instances) i.placement.position.x() -= middle;
}

}  // namespace marionette
