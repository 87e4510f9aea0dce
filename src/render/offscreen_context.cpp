#include "render/offscreen_context.hpp"

#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <stdexcept>
#include <string>

namespace marionette::render {

namespace {
std::string eglErrorText(const char* what) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", unsigned(eglGetError()));
    return std::string("offscreen rendering: ") + what + " (EGL error " + code + ")";
}
}  // namespace

struct OffscreenContext::Impl {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
};

OffscreenContext::OffscreenContext() : impl_(std::make_unique<Impl>()) {
    // Mesa's surfaceless platform needs no display server: the context renders into FBOs only.
    if (!epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless"))
        throw std::runtime_error("offscreen rendering: EGL has no surfaceless platform "
                                 "(install libegl-mesa0 and libgl1-mesa-dri)");
    impl_->display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (impl_->display == EGL_NO_DISPLAY) throw std::runtime_error(eglErrorText("no surfaceless EGL display"));
    EGLint major = 0, minor = 0;
    if (!eglInitialize(impl_->display, &major, &minor))
        throw std::runtime_error(eglErrorText("cannot initialize EGL"));
    if (!eglBindAPI(EGL_OPENGL_API)) {
        eglTerminate(impl_->display);
        throw std::runtime_error(eglErrorText("EGL cannot bind OpenGL"));
    }
    const EGLint configAttributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                       EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configCount = 0;
    // Surfaceless contexts may use no config at all; take one when offered, else none.
    if (!eglChooseConfig(impl_->display, configAttributes, &config, 1, &configCount) || configCount == 0)
        config = nullptr;
    const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                        EGL_NONE};
    impl_->context = eglCreateContext(impl_->display, config, EGL_NO_CONTEXT, contextAttributes);
    if (impl_->context == EGL_NO_CONTEXT) {
        const std::string message = eglErrorText("cannot create an OpenGL 3.3 core context");
        eglTerminate(impl_->display);
        throw std::runtime_error(message);
    }
    makeCurrent();
}

OffscreenContext::~OffscreenContext() {
    eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(impl_->display, impl_->context);
    eglTerminate(impl_->display);
}

void OffscreenContext::makeCurrent() {
    if (!eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl_->context))
        throw std::runtime_error(eglErrorText("cannot make the context current"));
}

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
