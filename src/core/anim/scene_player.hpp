// Plays a scene: at scene time t, every instance whose `animation` has a clip takes that
// clip's pose at clipTime(t - timeOffset, duration, loop). One sampling job per instance,
// rebuilt only when its clip or character changes, so playing costs no search and no
// allocation per frame. The viewer's timeline and `render` to video both play through it.
#pragma once

#include <vector>

#include "core/anim/sampling_job.hpp"
#include "core/scene/scene.hpp"

namespace marionette {

class ScenePlayer {
public:
    // Poses the animated instances for scene time `time`; the others are left alone.
    // Throws std::invalid_argument when an instance's clip does not fit its character.
    void apply(Scene& scene, float time);

private:
    struct Slot {
        ClipPtr clip;
        const Character* character = nullptr;
        ClipSampler sampler;
        Pose pose;
    };
    std::vector<Slot> slots_;
};

// When the scene's motion ends: the latest timeOffset + clip duration of its animated
// instances (0 when none is animated).
float sceneAnimationEnd(const Scene& scene);
// True when some instance has a clip.
bool sceneIsAnimated(const Scene& scene);

}  // namespace marionette
