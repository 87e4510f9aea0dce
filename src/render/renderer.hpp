// The renderer: draws a scene (each visible instance's mesh or skeleton, placed in the
// world), world axes and a floor grid with an orbit camera into a viewport of the current
// framebuffer. OpenGL 3.3 core; it knows no window: the viewer calls it inside its GLFW
// window, `marionette render` and the tests inside an OffscreenContext.
//
// The scene is const: the renderer reads each instance's forward kinematics and skinning
// (evaluated once per pose change, core/scene/instance.hpp) and changes nothing in it.
// It keeps per-character GPU buffers, made on first draw, shared by the character's
// instances and reused while the Character lives.
//
// A Renderer needs a current GL context for its whole life (construction, every call, and
// destruction). draw() leaves the viewport and scissor set to the viewport it was given.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/scene/scene.hpp"
#include "render/camera.hpp"
#include "render/view_options.hpp"

namespace marionette::render {

class Renderer {
public:
    // Throws std::runtime_error when no GL 3.3+ core context is current.
    Renderer();
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Clears the viewport to the background and draws the scene's visible instances.
    void draw(const Scene& scene, const OrbitCamera& camera, const ViewOptions& options, const Viewport& viewport);

    // The vertices the GPU skinning shader makes for `instance` under `method` (character
    // space), read back with transform feedback: the check that the shader agrees with the
    // CPU kernels. Throws when the method has no GPU variant.
    std::vector<Vec3> gpuSkinnedPositions(const Instance& instance, const SkinningMethod& method);

    // Waits until everything drawn so far is done (glFinish): for timings.
    void finish();

    // "OpenGL 4.5 (Core Profile) Mesa ..., llvmpipe ...": what the context is.
    std::string glDescription() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace marionette::render
