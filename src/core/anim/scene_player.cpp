#include "core/anim/scene_player.hpp"

#include <algorithm>

#include "core/anim/clip_evaluation.hpp"

namespace marionette {

void ScenePlayer::apply(Scene& scene, float time) {
    slots_.resize(scene.instances.size());
    for (std::size_t i = 0; i < scene.instances.size(); ++i) {
        Instance& instance = scene.instances[i];
        const InstanceAnimation& a = instance.animation;
        if (!a.clip) continue;
        Slot& slot = slots_[i];
        if (slot.clip != a.clip || slot.character != &instance.character()) {
            slot.sampler = ClipSampler(a.clip, instance.character().skeleton);
            slot.clip = a.clip;
            slot.character = &instance.character();
        }
        slot.sampler.sample(clipTime(time - a.timeOffset, a.clip->duration, a.loop), slot.pose);
        instance.setPose(slot.pose);
    }
}

float sceneAnimationEnd(const Scene& scene) {
    float end = 0;
    for (const Instance& i : scene.instances)
        if (i.animation.clip) end = std::max(end, i.animation.timeOffset + i.animation.clip->duration);
    return end;
}

bool sceneIsAnimated(const Scene& scene) {
    return std::any_of(scene.instances.begin(), scene.instances.end(), [](const Instance& i) { return bool(i.animation.clip); });
}

}  // namespace marionette
