#include "render/shadow_map.hpp"

#include <epoxy/gl.h>
#include <stdexcept>

namespace marionette::render {

Mat4 lightViewProjection(const Vec3& direction, const Vec3& center, float radius) {
    const Vec3 forward = direction.normalized();
    // Any up that is not along the light will do; the map is square.
    const Vec3 helper = std::abs(forward.y()) < 0.9f ? Vec3::UnitY() : Vec3::UnitZ();
    const Vec3 right = forward.cross(helper).normalized();
    const Vec3 up = right.cross(forward);
    const Vec3 eye = center - 2.0f * radius * forward;
    Mat4 view = Mat4::Identity();
    view.block<1, 3>(0, 0) = right.transpose();
    view.block<1, 3>(1, 0) = up.transpose();
    view.block<1, 3>(2, 0) = -forward.transpose();
    view.block<3, 1>(0, 3) = -(view.topLeftCorner<3, 3>() * eye);
    // Depth from the eye, 2r in front of the casters' center, to 3r behind it: the floor
    // behind the casters falls inside the box. Farther points are clamped by the lookup.
    const float nearPlane = 0.0f, farPlane = 5.0f * radius;
    Mat4 ortho = Mat4::Identity();
    ortho(0, 0) = 1.0f / radius;
    ortho(1, 1) = 1.0f / radius;
    ortho(2, 2) = -2.0f / (farPlane - nearPlane);
    ortho(2, 3) = -(farPlane + nearPlane) / (farPlane - nearPlane);
    return ortho * view;
}

ShadowMap::ShadowMap(int size) : size_(size) {
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, size_, size_, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
    // Linear filtering of a compared depth texture: each tap is itself a 2x2 PCF.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glBindTexture(GL_TEXTURE_2D, 0);

    GLint previous = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
    glGenFramebuffers(1, &framebuffer_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer_);
    glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, texture_, 0);
    glDrawBuffer(GL_NONE);
    const GLenum status = glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(previous));
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        glDeleteFramebuffers(1, &framebuffer_);
        glDeleteTextures(1, &texture_);
        throw std::runtime_error("renderer: the shadow map's framebuffer is incomplete");
    }
}

ShadowMap::~ShadowMap() {
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteTextures(1, &texture_);
}

void ShadowMap::render(const Mat4& lightViewProjection, const std::function<void(const Mat4&)>& drawCasters) {
    GLint previous = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer_);
    glDisable(GL_SCISSOR_TEST);
    glViewport(0, 0, size_, size_);
    glDepthMask(GL_TRUE);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    drawCasters(lightViewProjection);
    matrix_ = lightViewProjection;
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(previous));
}

}  // namespace marionette::render
