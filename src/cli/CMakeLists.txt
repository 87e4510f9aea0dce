# The marionette command line: thin wrappers over the core (and the viewer, when built).
add_library(marionette_cli_commands STATIC
  commands.cpp
  exit_status.cpp
  option_values.cpp
  model_options.cpp
  scene_source.cpp
  pose_options.cpp
  info_command.cpp
  pose_command.cpp
  joints_command.cpp
  retarget_command.cpp
  ik_command.cpp
  bench_command.cpp
  weights_command.cpp
  check_command.cpp
  psd_option.cpp
  metrics_command.cpp
  sweep_command.cpp
  sweep_plot.cpp
  progress_bar.cpp
  meshik_command.cpp
  convert_command.cpp
)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(marionette_cli_commands PUBLIC marionette_core CLI11::CLI11 PRIVATE nlohmann_json::nlohmann_json)
# `sweep` plots with PLplot (Debian's libplplot-dev) and writes the PNG with stb.
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
pkg_check_modules(CLI_STB REQUIRED IMPORTED_TARGET stb)
target_link_libraries(marionette_cli_commands PRIVATE PkgConfig::PLPLOT PkgConfig::CLI_STB)

add_executable(marionette main.cpp)
target_link_libraries(marionette PRIVATE marionette_cli_commands)

# The renderer (src/render), when it is built: `marionette render`.
if(TARGET marionette_render)
  target_sources(marionette_cli_commands PRIVATE render_command.cpp render_video.cpp bench_scene_command.cpp)
  target_link_libraries(marionette_cli_commands PUBLIC marionette_render marionette_video)
  target_compile_definitions(marionette_cli_commands PUBLIC MARIONETTE_HAVE_RENDER)
endif()

# The viewer (src/app), when it is built: `marionette view` and the bare `marionette [MODEL]`.
if(TARGET marionette_app)
  target_sources(marionette_cli_commands PRIVATE view_command.cpp)
  target_link_libraries(marionette_cli_commands PUBLIC marionette_app)
  target_compile_definitions(marionette_cli_commands PUBLIC MARIONETTE_HAVE_VIEWER)
endif()
