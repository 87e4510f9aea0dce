// A scene: instances of characters, each with its own pose and placement, the settings
// they are shown with (camera, light, floor), and the selection's currency, a (instance,
// joint) pair.
#pragma once

#include <vector>

#include "core/scene/instance.hpp"
#include "core/scene/scene_settings.hpp"

namespace marionette {

// A joint of one instance: what picking returns and what a selection holds.
struct JointRef {
    int instance = -1;
    int joint = -1;
    bool valid() const { return instance >= 0 && joint >= 0; }
    friend bool operator==(const JointRef&, const JointRef&) = default;
};

struct Scene {
    std::vector<Instance> instances;  // addressed by index: a selection holds indices, never pointers
    SceneSettings settings;           // camera, key light, floor, shadows, reflection

    bool empty() const { return instances.empty(); }
    int size() const { return static_cast<int>(instances.size()); }
};

}  // namespace marionette
