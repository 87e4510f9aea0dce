// A GLFW window with an OpenGL 3.3 core-profile context, current on the calling thread.
// GLFW is initialized by the first window and terminated with the last.
#pragma once

#include <stdexcept>
#include <string>

struct GLFWwindow;

namespace marionette::app {

// There is no screen to open a window on (no DISPLAY, or the X server refused us).
class NoDisplayError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class GlWindow {
public:
    // Throws NoDisplayError when GLFW cannot reach a display, std::runtime_error when the
    // display has no OpenGL 3.3 core profile.
    GlWindow(int width, int height, const std::string& title);
    ~GlWindow();
    GlWindow(const GlWindow&) = delete;
    GlWindow& operator=(const GlWindow&) = delete;

    GLFWwindow* handle() const { return window_; }
    void setTitle(const std::string& title);
    // The framebuffer's size in pixels (differs from the window's on high-DPI screens).
    void framebufferSize(int& width, int& height) const;
    void swapBuffers();

private:
    GLFWwindow* window_ = nullptr;
};

}  // namespace marionette::app
