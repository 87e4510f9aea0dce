#include "render/offscreen_context.hpp"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

namespace marionette::render {

namespace {

std::string eglErrorCode() {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", unsigned(eglGetError()));
    return std::string("EGL error ") + code;
}

std::string eglErrorText(const char* what) { return std::string("offscreen rendering: ") + what + " (" + eglErrorCode() + ")"; }

bool hasClientExtension(const char* name) { return epoxy_has_egl_extension(EGL_NO_DISPLAY, name); }

bool listed(const char* extensions, const char* name) {
    if (!extensions) return false;
    const std::size_t n = std::strlen(name);
    for (const char* at = std::strstr(extensions, name); at; at = std::strstr(at + 1, name))
        if ((at == extensions || at[-1] == ' ') && (at[n] == ' ' || at[n] == '\0')) return true;
    return false;
}

// EGL hands out one EGLDisplay per platform and device, and eglTerminate ends it for every
// context on it: two OffscreenContexts on one display (tests make several) count their uses,
// and the last one terminates it.
std::mutex displaysMutex;
std::map<EGLDisplay, int> displayUses;

bool initializeDisplay(EGLDisplay display) {
    std::lock_guard<std::mutex> lock(displaysMutex);
    EGLint major = 0, minor = 0;
    if (displayUses[display] == 0 && !eglInitialize(display, &major, &minor)) {
        displayUses.erase(display);
        return false;
    }
    ++displayUses[display];
    return true;
}

void releaseDisplay(EGLDisplay display) {
    std::lock_guard<std::mutex> lock(displaysMutex);
    if (--displayUses[display] > 0) return;
    displayUses.erase(display);
    eglTerminate(display);
}

// A display with a current-able OpenGL 3.3 core context on it, or why not.
struct Opened {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    EGLSurface surface = EGL_NO_SURFACE;  // a 1x1 pbuffer where the display has no surfaceless contexts
    std::string failure;                  // empty when it worked
};

void close(Opened& o) {
    if (o.display == EGL_NO_DISPLAY) return;
    eglMakeCurrent(o.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (o.surface != EGL_NO_SURFACE) eglDestroySurface(o.display, o.surface);
    if (o.context != EGL_NO_CONTEXT) eglDestroyContext(o.display, o.context);
    releaseDisplay(o.display);
    o = Opened{};
}

Opened failed(Opened& o, const std::string& why) {
    close(o);
    o.failure = why;
    return o;
}

// Initializes `display` and makes an OpenGL 3.3 core context current on it.
Opened openContext(EGLDisplay display) {
    Opened o;
    if (display == EGL_NO_DISPLAY) return failed(o, "no EGL display (" + eglErrorCode() + ")");
    if (!initializeDisplay(display)) return failed(o, "cannot initialize EGL (" + eglErrorCode() + ")");
    o.display = display;
    if (!eglBindAPI(EGL_OPENGL_API)) return failed(o, "EGL cannot bind OpenGL (" + eglErrorCode() + ")");
    const bool surfaceless = listed(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context");
    const EGLint configAttributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configCount = 0;
    // Surfaceless contexts may use no config at all; take one when offered, else none.
    if (!eglChooseConfig(display, configAttributes, &config, 1, &configCount) || configCount == 0) {
        if (!surfaceless) return failed(o, "no pbuffer config for OpenGL");
        config = nullptr;
    }
    const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                        EGL_NONE};
    o.context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
    if (o.context == EGL_NO_CONTEXT) return failed(o, "no OpenGL 3.3 core context (" + eglErrorCode() + ")");
    if (!surfaceless) {
        const EGLint pbufferAttributes[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
        o.surface = eglCreatePbufferSurface(display, config, pbufferAttributes);
        if (o.surface == EGL_NO_SURFACE) return failed(o, "no pbuffer surface (" + eglErrorCode() + ")");
    }
    if (!eglMakeCurrent(display, o.surface, o.surface, o.context))
        return failed(o, "cannot make the context current (" + eglErrorCode() + ")");
    return o;
}

std::string glVersionText() {
    const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return "OpenGL " + std::to_string(epoxy_gl_version() / 10) + "." + std::to_string(epoxy_gl_version() % 10) +
           " core on " + (renderer ? renderer : "an unnamed renderer");
}

// The device platform: each EGL device in turn, hardware first come first served.
Opened openOnDevice(bool takeSoftware, std::vector<std::string>& attempts) {
    if (!(hasClientExtension("EGL_EXT_device_enumeration") || hasClientExtension("EGL_EXT_device_base")) ||
        !hasClientExtension("EGL_EXT_platform_device")) {
        attempts.push_back("device: EGL has no device platform (EGL_EXT_device_enumeration, EGL_EXT_platform_device)");
        return {};
    }
    EGLint count = 0;
    if (!eglQueryDevicesEXT(0, nullptr, &count) || count <= 0) {
        attempts.push_back("device: no EGL devices");
        return {};
    }
    std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
    eglQueryDevicesEXT(count, devices.data(), &count);
    devices.resize(static_cast<std::size_t>(std::max<EGLint>(count, 0)));
    std::string tried;
    for (std::size_t i = 0; i < devices.size(); ++i) {
        const char* extensions = eglQueryDeviceStringEXT(devices[i], EGL_EXTENSIONS);
        std::string name = "device " + std::to_string(i);
        if (listed(extensions, "EGL_EXT_device_drm")) {
            if (const char* file = eglQueryDeviceStringEXT(devices[i], EGL_DRM_DEVICE_FILE_EXT)) name += " (" + std::string(file) + ")";
        }
        if (listed(extensions, "EGL_MESA_device_software")) {
            name += " (software)";
            if (!takeSoftware) {
                tried += (tried.empty() ? "" : "; ") + name + ": passed over, the surfaceless platform gives the same";
                continue;
            }
        }
        Opened o = openContext(eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr));
        if (o.failure.empty()) {
            attempts.push_back("device: " + name + ": " + glVersionText());
            return o;
        }
        tried += (tried.empty() ? "" : "; ") + name + ": " + o.failure;
    }
    attempts.push_back("device: " + std::to_string(devices.size()) + (devices.size() == 1 ? " device" : " devices") +
                       ", none used (" + tried + ")");
    return {};
}

Opened openSurfaceless(std::vector<std::string>& attempts) {
    if (!hasClientExtension("EGL_MESA_platform_surfaceless")) {
        attempts.push_back("surfaceless: EGL has no surfaceless platform (install libegl-mesa0 and libgl1-mesa-dri)");
        return {};
    }
    Opened o = openContext(eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr));
    attempts.push_back("surfaceless: " + (o.failure.empty() ? glVersionText() : o.failure));
    return o;
}

}  // namespace

struct OffscreenContext::Impl {
    Opened opened;
    std::string platform;
    std::vector<std::string> attempts;
};

OffscreenContext::OffscreenContext() : impl_(std::make_unique<Impl>()) {
    const char* forced = std::getenv("MARIONETTE_EGL_PLATFORM");
    const std::string only = forced ? forced : "";
    if (!only.empty() && only != "device" && only != "surfaceless")
        throw std::runtime_error("offscreen rendering: MARIONETTE_EGL_PLATFORM=" + only + ": give device or surfaceless");
    auto& a = impl_->attempts;
    if (only != "surfaceless") {
        impl_->opened = openOnDevice(only == "device", a);
        if (impl_->opened.display != EGL_NO_DISPLAY) impl_->platform = "device";
    }
    if (impl_->platform.empty() && only != "device") {
        impl_->opened = openSurfaceless(a);
        if (impl_->opened.display != EGL_NO_DISPLAY) impl_->platform = "surfaceless";
    }
    if (impl_->platform.empty()) {
        std::string tried;
        for (const auto& line : a) tried += "\n  " + line;
        throw std::runtime_error("offscreen rendering: no EGL platform gives an OpenGL 3.3 core context; tried:" + tried);
    }
}

OffscreenContext::~OffscreenContext() { close(impl_->opened); }

void OffscreenContext::makeCurrent() {
    const Opened& o = impl_->opened;
    if (!eglMakeCurrent(o.display, o.surface, o.surface, o.context))
        throw std::runtime_error(eglErrorText("cannot make the context current"));
}

std::string OffscreenContext::platform() const { return impl_->platform; }

const std::vector<std::string>& OffscreenContext::attempts() const { return impl_->attempts; }

OffscreenFramebuffer::OffscreenFramebuffer(int width, int height, int samples)
    : width_(width), height_(height), samples_(samples) {
    if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
        throw std::runtime_error("offscreen rendering: image size " + std::to_string(width) + "x" +
                                 std::to_string(height) + " is out of range (1..16384)");
    GLint maxSize = 0, maxSamples = 1;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    if (width > maxSize || height > maxSize)
        throw std::runtime_error("offscreen rendering: image size " + std::to_string(width) + "x" +
                                 std::to_string(height) + " is larger than this driver allows (" +
                                 std::to_string(maxSize) + " a side)");
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    if (samples_ > maxSamples) samples_ = maxSamples;
    if (samples_ < 1) samples_ = 1;
    while (glGetError() != GL_NO_ERROR) {
    }  // start from a clean error state, so a failure below is ours

    auto makeTarget = [&](unsigned& fbo, unsigned& color, unsigned* depth, int sampleCount) {
        glGenFramebuffers(1, &fbo);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        glGenRenderbuffers(1, &color);
        glBindRenderbuffer(GL_RENDERBUFFER, color);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, sampleCount > 1 ? sampleCount : 0, GL_RGBA8, width, height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
        if (depth) {
            glGenRenderbuffers(1, depth);
            glBindRenderbuffer(GL_RENDERBUFFER, *depth);
            glRenderbufferStorageMultisample(GL_RENDERBUFFER, sampleCount > 1 ? sampleCount : 0,
                                             GL_DEPTH24_STENCIL8, width, height);
            glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, *depth);
        }
        if (glGetError() == GL_OUT_OF_MEMORY)
            throw std::runtime_error("offscreen rendering: not enough memory for a " + std::to_string(width) + "x" +
                                     std::to_string(height) + " image with " + std::to_string(sampleCount) +
                                     " samples (try a smaller --size or --samples 1)");
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw std::runtime_error("offscreen rendering: the framebuffer is incomplete");
    };
    makeTarget(fbo_, color_, &depth_, samples_);
    if (samples_ > 1) makeTarget(resolveFbo_, resolveColor_, nullptr, 1);
    bind();
}

OffscreenFramebuffer::~OffscreenFramebuffer() {
    const unsigned buffers[] = {color_, depth_, resolveColor_};
    glDeleteRenderbuffers(3, buffers);
    const unsigned framebuffers[] = {fbo_, resolveFbo_};
    glDeleteFramebuffers(2, framebuffers);
}

void OffscreenFramebuffer::bind() {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, width_, height_);
}

Image OffscreenFramebuffer::read() {
    unsigned source = fbo_;
    if (samples_ > 1) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo_);
        glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        source = resolveFbo_;
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, source);
    Image image = readPixels(0, 0, width_, height_);
    bind();
    return image;
}

}  // namespace marionette::render
