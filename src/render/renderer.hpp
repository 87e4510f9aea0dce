// The renderer: draws posed characters (mesh, skeleton), world axes and a floor grid with an
// orbit camera into a viewport of the current framebuffer. OpenGL 3.3 core; it knows no
// window: the viewer calls it inside its GLFW window, `marionette render` and the tests
// inside an OffscreenContext.
//
// A Renderer needs a current GL context for its whole life (construction, every call, and
// destruction) and keeps per-character GPU buffers, made on first draw and reused while the
// Character lives. draw() leaves the viewport and scissor set to the viewport it was given.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/posed_character.hpp"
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

    // Clears the viewport to the background and draws the characters, each under its own
    // pose (and rootOffset, which places it in the world). Applies options.skinningMethod
    // to each character before it is drawn.
    void draw(const std::vector<PosedCharacter*>& characters, const OrbitCamera& camera,
              const ViewOptions& options, const Viewport& viewport);
    void draw(PosedCharacter& character, const OrbitCamera& camera, const ViewOptions& options,
              const Viewport& viewport) {
        draw(std::vector<PosedCharacter*>{&character}, camera, options, viewport);
    }

    // The vertices the GPU skinning shader makes for `character` under `method`, read back
    // with transform feedback: the check that the shader agrees with the CPU kernels.
    std::vector<Vec3> gpuSkinnedPositions(PosedCharacter& character, SkinningMethod method);

    // "OpenGL 4.5 (Core Profile) Mesa ..., llvmpipe ...": what the context is.
    std::string glDescription() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace marionette::render
