// A scene's own settings as the renderer takes them: its floor, shadows, reflection and key
// light into ViewOptions, and its camera (degrees, as `render --camera` gives them) into
// an OrbitCamera. `render S.scene`, `view S.scene` and the viewer's tools all use these.
#pragma once

#include "core/scene/scene.hpp"
#include "render/camera.hpp"
#include "render/view_options.hpp"

namespace marionette::render {

// The view `render` and the viewer open with when nothing says otherwise.
constexpr float kDefaultYawDegrees = 20.0f;
constexpr float kDefaultPitchDegrees = 8.6f;

void applySceneSettings(const SceneSettings& settings, ViewOptions& options);

// The scene's camera: what it sets, and for what it leaves unset the default angles and a
// target and distance that frame the scene (its rest bounds and its posed joints, so the
// characters stay where they would stand unposed and a raised limb still fits; found
// without skinning, so GPU-skinned instances keep no skinned positions).
OrbitCamera sceneCamera(const Scene& scene, float aspect);

// What `camera` sets, and only that, onto an orbit camera.
void applySceneCamera(const SceneCamera& camera, OrbitCamera& out);
// The orbit camera as a scene file stores it (degrees).
SceneCamera sceneCameraOf(const OrbitCamera& camera);

// Degrees to the camera's radians, the pitch held inside (-89, 89) as render --camera does.
void setCameraAngles(OrbitCamera& camera, float yawDegrees, float pitchDegrees);

}  // namespace marionette::render
