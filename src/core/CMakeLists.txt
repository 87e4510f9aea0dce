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
  skinning/scalar_skinning.cpp
  skinning/packed_skin.cpp
  skinning/dual_quaternion.cpp
  skinning/thread_pool.cpp
  skinning/fast_skinning.cpp
  skinning/kernels_sse2.cpp
  skinning/kernels_avx2.cpp
  skinning/kernels_avx512.cpp
  skinning/random_rig.cpp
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
  builtin/joint_layout.cpp
  builtin/automatic_skin.cpp
  builtin/quadruped.cpp
  builtin/desk_lamp.cpp
  rig_check.cpp
  weights/bone_segments.cpp
  weights/weld.cpp
  weights/occlusion_bvh.cpp
  weights/cotangent_laplacian.cpp
  weights/heat_sources.cpp
  weights/bone_heat.cpp
  weights/weight_agreement.cpp
)
target_include_directories(marionette_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
# One file per instruction set, each compiled for its own; fast_skinning.cpp picks at run time.
set_source_files_properties(skinning/kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
set_source_files_properties(skinning/kernels_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mfma;-Wno-maybe-uninitialized")  # GCC 12 warns inside its own intrinsics
target_link_libraries(marionette_core PUBLIC Eigen3::Eigen Threads::Threads)
