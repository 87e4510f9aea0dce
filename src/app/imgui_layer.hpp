// Dear ImGui on a GlWindow: the context and the GLFW and OpenGL 3 backends, for the life of
// this object. The GLFW backend chains to callbacks installed before it, so the viewer's own
// input callbacks must be set before an ImGuiLayer is made.
#pragma once

#include <vector>

struct GLFWwindow;

namespace marionette::app {

class ImGuiLayer {
public:
    explicit ImGuiLayer(GLFWwindow* window);
    ~ImGuiLayer();
    ImGuiLayer(const ImGuiLayer&) = delete;
    ImGuiLayer& operator=(const ImGuiLayer&) = delete;

    // A key went down (from the window's key callback). Dear ImGui 1.86 reads key state once
    // a frame, so a key pressed and released between two frames (a quick tap on a slow
    // frame) would pass it by; a key noted here is held down for one frame instead.
    void notePress(int key) { pressed_.push_back(key); }
    void beginFrame();
    // Draws what the frame's ImGui calls made, over whatever is in the framebuffer.
    void endFrame();

private:
    std::vector<int> pressed_;  // since the last frame
    std::vector<int> held_;     // held down for ImGui this frame though already released
};

}  // namespace marionette::app
