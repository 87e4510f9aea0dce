# The interactive viewer: GLFW window, Dear ImGui panels, input mapping. Thin: it draws with
# src/render and deforms with src/core; it holds no skinning logic of its own.
#
#   document/  the document (scene, selection, undo history) and its commands
#   tools/     the tool interface, the tools, and the tool list (tools/tool_list.def)
#   .          the frame loop (viewer_app), the window, ImGui, file dialog, test probe

# The viewer's state and rules without GL, ImGui or a window, so tests need no display.
add_library(marionette_app_model STATIC
  document/command.hpp
  document/history.cpp
  document/selection.cpp
  document/document.cpp
  document/pose_commands.cpp
  document/clip_commands.cpp
  document/scene_commands.cpp
  tools/pane_view.cpp
  tools/rotate_gizmo.cpp
  tools/sculpt_brush.cpp
  status_line.cpp
  directory_listing.cpp
  auto_weights_job.cpp
  slider_format.cpp
)
target_link_libraries(marionette_app_model PUBLIC marionette_core marionette_render)

pkg_check_modules(VIEWER_IMGUI REQUIRED IMPORTED_TARGET imgui stb)
pkg_check_modules(VIEWER_GLFW REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(VIEWER_EPOXY REQUIRED IMPORTED_TARGET epoxy)

# Debian ships ImGui's platform and GL backends as sources to compile into the program.
set(IMGUI_BACKENDS_DIR /usr/share/doc/libimgui-dev/examples/backends)
set(IMGUI_BACKEND_SOURCES ${IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp ${IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp)
set_source_files_properties(${IMGUI_BACKEND_SOURCES} PROPERTIES COMPILE_OPTIONS "-w")  # not our code to fix
# ImGui 1.86's bundled GL loader (imgui_impl_opengl3_loader.h) writes past its own table
# (UBSan: index 53 out of bounds for GL3WglProc[53]); load GL through libepoxy, as the
# rest of the program does, instead.
set_property(SOURCE ${IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp APPEND PROPERTY
             COMPILE_OPTIONS -DIMGUI_IMPL_OPENGL_LOADER_CUSTOM -include epoxy/gl.h)

# The tools: every tools/*_tool.cpp, so that a new tool is its file plus its line in
# tools/tool_list.def (CONFIGURE_DEPENDS re-globs when a file is added).
file(GLOB VIEWER_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/*_tool.cpp)

add_library(marionette_app STATIC
  gl_window.cpp
  imgui_layer.cpp
  file_dialog.cpp
  ui_probe.cpp
  viewer_keys.cpp
  viewer_app.cpp
  viewer_ui.cpp
  tools/tool.cpp
  tools/tool_list.cpp
  ${VIEWER_TOOL_SOURCES}
  ${IMGUI_BACKEND_SOURCES}
)
target_include_directories(marionette_app PRIVATE /usr/include/imgui/backends)
target_link_libraries(marionette_app PUBLIC marionette_app_model marionette_render
                      PkgConfig::VIEWER_IMGUI PkgConfig::VIEWER_GLFW PkgConfig::VIEWER_EPOXY)
