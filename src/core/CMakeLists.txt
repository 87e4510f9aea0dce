# marionette_core: everything that is true without a screen. No GL, no window.
# One folder per concept (docs/architecture.md), each listing its own files in its
# sources.cmake: a new format, skinning method or solver is one new file there plus one
# line in its folder's table.
add_library(marionette_core STATIC
  error.cpp
  math.cpp
  matrix_stack.cpp
)
foreach(folder rig pose anim skinning scene io builtin weights metrics psd meshik ik)
  include(${folder}/sources.cmake)
endforeach()
target_include_directories(marionette_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
# One file per instruction set, each compiled for its own; fast_skinning.cpp picks at run time.
set_source_files_properties(skinning/kernels/kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
set_source_files_properties(skinning/kernels/kernels_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mfma;-Wno-maybe-uninitialized")  # GCC 12 warns inside its own intrinsics
target_link_libraries(marionette_core PUBLIC Eigen3::Eigen Threads::Threads)
