#include "render/floor_reflection.hpp"

#include <algorithm>
#include <cmath>
#include <epoxy/gl.h>
#include <stdexcept>

namespace marionette::render {

Mat4 mirrorAcross(float height) {
    Mat4 m = Mat4::Identity();
    m(1, 1) = -1.0f;
    m(1, 3) = 2.0f * height;
    return m;
}

Mat4 obliqueProjection(const Mat4& projection, const Vec4& viewPlane) {
    // The corner of the view frustum opposite the plane, in view space; scaling the plane
    // so that it passes through the new near plane there keeps the far plane sensible.
    const Vec4 corner = projection.inverse() * Vec4(viewPlane.x() > 0 ? 1.0f : viewPlane.x() < 0 ? -1.0f : 0.0f,
                                                    viewPlane.y() > 0 ? 1.0f : viewPlane.y() < 0 ? -1.0f : 0.0f, 1.0f, 1.0f);
    const Vec4 c = viewPlane * (2.0f / viewPlane.dot(corner));
    Mat4 out = projection;
    out.row(2) = c.transpose() - projection.row(3);
    return out;
}

FloorReflection::~FloorReflection() {
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteTextures(1, &color_);
    glDeleteTextures(1, &depth_);
}

void FloorReflection::resize(int width, int height) {
    if (width == width_ && height == height_ && framebuffer_) return;
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteTextures(1, &color_);
    glDeleteTextures(1, &depth_);
    auto texture = [&](unsigned& name, GLint internal, GLenum format, GLenum type) {
        glGenTextures(1, &name);
        glBindTexture(GL_TEXTURE_2D, name);
        glTexImage2D(GL_TEXTURE_2D, 0, internal, width, height, 0, format, type, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    };
    texture(color_, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE);
    texture(depth_, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);  // depths are not blended
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    glGenFramebuffers(1, &framebuffer_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer_);
    glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_, 0);
    glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_, 0);
    if (glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("renderer: the reflection's framebuffer is incomplete");
    width_ = width;
    height_ = height;
}

void FloorReflection::render(const Viewport& viewport, const Mat4& view, const Mat4& projection, float height,
                             const std::function<void(const Mat4&, const Mat4&)>& drawScene) {
    GLint previous = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
    resize(viewport.width, viewport.height);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer_);
    glDisable(GL_SCISSOR_TEST);
    glViewport(0, 0, width_, height_);
    GLfloat clearColor[4] = {};
    glGetFloatv(GL_COLOR_CLEAR_VALUE, clearColor);
    glClearColor(0, 0, 0, 0);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glClearColor(clearColor[0], clearColor[1], clearColor[2], clearColor[3]);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);

    // The mirrored scene lies below the floor: keep y <= height (a tiny margin below it, so
    // a foot on the floor is not cut at its sole), in the camera's view space.
    const Vec4 worldPlane(0, -1, 0, height + 1e-4f * std::max(1.0f, std::abs(height)));
    const Vec4 viewPlane = view.inverse().transpose() * worldPlane;
    const Mat4 clipped = obliqueProjection(projection, viewPlane);
    drawScene(view * mirrorAcross(height), clipped);
    clipToWorld_ = (clipped * view).inverse();
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(previous));
}

}  // namespace marionette::render
