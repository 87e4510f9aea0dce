#include "app/gl_window.hpp"

#include <epoxy/gl.h>
#include <GLFW/glfw3.h>

namespace marionette::app {

namespace {
std::string lastGlfwError;

void rememberGlfwError(int, const char* description) { lastGlfwError = description ? description : "unknown error"; }
}  // namespace

GlWindow::GlWindow(int width, int height, const std::string& title) {
    glfwSetErrorCallback(rememberGlfwError);
    if (!glfwInit()) throw NoDisplayError("cannot open a window: " + lastGlfwError);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, 4);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window_) {
        const std::string why = lastGlfwError;
        glfwTerminate();
        throw std::runtime_error("cannot create an OpenGL 3.3 core window: " + why);
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(1);
    glEnable(GL_MULTISAMPLE);
}

GlWindow::~GlWindow() {
    glfwDestroyWindow(window_);
    glfwTerminate();
}

void GlWindow::setTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }

void GlWindow::framebufferSize(int& width, int& height) const { glfwGetFramebufferSize(window_, &width, &height); }

void GlWindow::swapBuffers() { glfwSwapBuffers(window_); }

}  // namespace marionette::app
