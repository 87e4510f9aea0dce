# marionette_render: turns posed characters into pixels. OpenGL 3.3 core through libepoxy;
# knows no window. The offscreen context (EGL, Mesa's surfaceless platform) lives here too.
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

add_library(marionette_render STATIC
  camera.cpp
  view_options.cpp
  color_modes.cpp
  strain_colors.cpp
  weight_colors.cpp
  legend_image.cpp
  skeleton_geometry.cpp
  image.cpp
  offscreen_context.cpp
  gl_program.cpp
  shaders.cpp
  primitives.cpp
  floor_grid.cpp
  gpu_skinning.cpp
  character_buffers.cpp
  texture_cache.cpp
  renderer.cpp
  pick_ray.cpp
)
target_link_libraries(marionette_render PUBLIC marionette_core PRIVATE PkgConfig::EPOXY PkgConfig::STB)
