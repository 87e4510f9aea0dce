// Where things are: the bounds of instances and scenes, in world space (placement applied).
#pragma once

#include "core/rig/mesh.hpp"
#include "core/scene/scene.hpp"

namespace marionette {

// The rest pose's bounds of an instance (its mesh, or its joints when it has no mesh),
// placed in the world: steady while the user poses, so a floor under it stays put.
Bounds restBounds(const Instance& instance);
// The bounds of the current skinned mesh and joints: what "frame the character" frames.
Bounds posedBounds(const Instance& instance);
// The rest bounds and the current pose's joints together: where the character reaches,
// found without skinning it. Cheap (a scene of 100 asks every frame for its shadows),
// and it leaves no skinned positions behind when the skinning runs on the GPU.
Bounds reachBounds(const Instance& instance);
// Unions over the visible instances ({0,0} when none).
Bounds sceneRestBounds(const Scene& scene);
Bounds scenePosedBounds(const Scene& scene);
Bounds sceneReachBounds(const Scene& scene);
// a and b together.
Bounds merge(const Bounds& a, const Bounds& b);

}  // namespace marionette
