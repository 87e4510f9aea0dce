# marionette_core: everything that is true without a screen. No GL, no window.
add_library(marionette_core STATIC
  error.cpp
  math.cpp
  matrix_stack.cpp
  skeleton.cpp
  pose.cpp
  mesh.cpp
  skin_weights.cpp
  character.cpp
  posed_character.cpp
  skinning/skinning.cpp
  io/text_scanner.cpp
  io/atomic_file.cpp
  io/skel_reader.cpp
  io/obj_reader.cpp
  io/obj_writer.cpp
  io/attach_reader.cpp
  io/pose_io.cpp
  io/model_loader.cpp
  builtin/generalized_cylinder.cpp
  builtin/humanoid.cpp
  builtin/builtin_characters.cpp
)
target_include_directories(marionette_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(marionette_core PUBLIC Eigen3::Eigen Threads::Threads)
