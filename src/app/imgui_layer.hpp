// Dear ImGui on a GlWindow: the context and the GLFW and OpenGL 3 backends, for the life of
// this object. The GLFW backend chains to callbacks installed before it, so the viewer's own
// input callbacks must be set before an ImGuiLayer is made.
#pragma once

struct GLFWwindow;

namespace marionette::app {

class ImGuiLayer {
public:
    explicit ImGuiLayer(GLFWwindow* window);
    ~ImGuiLayer();
    ImGuiLayer(const ImGuiLayer&) = delete;
    ImGuiLayer& operator=(const ImGuiLayer&) = delete;

    void beginFrame();
    // Draws what the frame's ImGui calls made, over whatever is in the framebuffer.
    void endFrame();
};

}  // namespace marionette::app
