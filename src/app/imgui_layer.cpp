#include "app/imgui_layer.hpp"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <GLFW/glfw3.h>

#include <algorithm>
#include <stdexcept>

namespace marionette::app {

ImGuiLayer::ImGuiLayer(GLFWwindow* window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the layout is fixed; no imgui.ini dropped in the user's directory
    ImGui::StyleColorsDark();
    ImGuiStyle& style = ImGui::GetStyle();
    style.WindowRounding = 0.0f;
    // Menus, popups and tooltips are opaque: the dark theme's are 6% see-through, which over
    // the panel's text makes them hard to read.
    for (ImGuiCol c : {ImGuiCol_PopupBg, ImGuiCol_MenuBarBg, ImGuiCol_WindowBg}) style.Colors[c].w = 1.0f;
    style.Colors[ImGuiCol_ModalWindowDimBg].w = 0.45f;
    if (!ImGui_ImplGlfw_InitForOpenGL(window, true) || !ImGui_ImplOpenGL3_Init("#version 330 core")) {
        ImGui::DestroyContext();
        throw std::runtime_error("cannot set up Dear ImGui on this OpenGL context");
    }
}

ImGuiLayer::~ImGuiLayer() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

void ImGuiLayer::beginFrame() {
    ImGuiIO& io = ImGui::GetIO();
    auto known = [&](int key) { return key >= 0 && key < int(IM_ARRAYSIZE(io.KeysDown)); };
    auto pressedAgain = [&](int key) { return std::find(pressed_.begin(), pressed_.end(), key) != pressed_.end(); };
    for (int key : held_)
        if (known(key) && !pressedAgain(key)) io.KeysDown[key] = false;  // its release, a frame late
    held_.clear();
    for (int key : pressed_)
        if (known(key) && !io.KeysDown[key]) {
            io.KeysDown[key] = true;
            held_.push_back(key);
        }
    pressed_.clear();
    io.KeyCtrl = io.KeysDown[GLFW_KEY_LEFT_CONTROL] || io.KeysDown[GLFW_KEY_RIGHT_CONTROL];
    io.KeyShift = io.KeysDown[GLFW_KEY_LEFT_SHIFT] || io.KeysDown[GLFW_KEY_RIGHT_SHIFT];
    io.KeyAlt = io.KeysDown[GLFW_KEY_LEFT_ALT] || io.KeysDown[GLFW_KEY_RIGHT_ALT];
    io.KeySuper = io.KeysDown[GLFW_KEY_LEFT_SUPER] || io.KeysDown[GLFW_KEY_RIGHT_SUPER];
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
}

void ImGuiLayer::endFrame() {
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace marionette::app
