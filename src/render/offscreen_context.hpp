// A headless OpenGL context: an OpenGL 3.3+ core-profile context with no window and no
// display server, made current on construction. Draw into an OffscreenFramebuffer, read it
// back with readPixels.
//
// EGL platforms, tried in order:
//   1. the device platform (EGL_EXT_device_enumeration + EGL_EXT_platform_device): a GPU's
//      own driver without X, as NVIDIA's offers; the first device that gives a 3.3 core
//      context is used. Mesa lists a software device there too; it is passed over, since
//      the surfaceless platform gives the same llvmpipe;
//   2. Mesa's surfaceless platform (EGL_MESA_platform_surfaceless): llvmpipe, or a GPU that
//      Mesa drives.
// MARIONETTE_EGL_PLATFORM=device or =surfaceless picks one platform only (device then takes
// software devices too, so that path can be tried on any Mesa machine).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "render/image.hpp"

namespace marionette::render {

class OffscreenContext {
public:
    // Throws std::runtime_error saying what was tried and what is missing when no platform
    // gives a context.
    OffscreenContext();
    ~OffscreenContext();
    OffscreenContext(const OffscreenContext&) = delete;
    OffscreenContext& operator=(const OffscreenContext&) = delete;

    void makeCurrent();
    // The EGL platform the context runs on: "device" or "surfaceless".
    std::string platform() const;
    // What was tried, in order, one line each ("device: 1 device, none with a GPU (software
    // device passed over)", "surfaceless: OpenGL 4.5 core"), for messages and tests.
    const std::vector<std::string>& attempts() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// A color + depth framebuffer object, multisampled (resolved on read) when samples > 1.
class OffscreenFramebuffer {
public:
    OffscreenFramebuffer(int width, int height, int samples = 4);
    ~OffscreenFramebuffer();
    OffscreenFramebuffer(const OffscreenFramebuffer&) = delete;
    OffscreenFramebuffer& operator=(const OffscreenFramebuffer&) = delete;

    int width() const { return width_; }
    int height() const { return height_; }
    // Binds it for drawing; draw with Viewport{0, 0, width(), height()}.
    void bind();
    // Resolves the samples and reads the whole picture, top row first.
    Image read();

private:
    int width_, height_, samples_;
    unsigned fbo_ = 0, color_ = 0, depth_ = 0;
    unsigned resolveFbo_ = 0, resolveColor_ = 0;
};

}  // namespace marionette::render
