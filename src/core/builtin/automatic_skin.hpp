// Built-in characters are skinned like any other mesh: by bone heat (core/weights). Their
// leaf joints are end markers (a fingertip, a lamp's rim), so leaves get no bone of their own.
#pragma once

#include "core/rig/character.hpp"

namespace marionette {

// Replaces c.weights with bone heat weights for c.skeleton and c.mesh. The built-in tubes
// overlap where limbs join the body, so some vertices inside another tube see no bone and get
// their weights by diffusion; that is expected and not reported as a warning.
void skinWithBoneHeat(Character& c, int maxInfluences = kDefaultMaxInfluences);

}  // namespace marionette
