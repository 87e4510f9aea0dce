# core/skinning: the skinning method table, its entries, and the kernels they share.
# Paths are relative to src/core. A new file here: one line.
target_sources(marionette_core PRIVATE
  skinning/skinning_methods.cpp
  skinning/linear_blend_method.cpp
  skinning/dual_quaternion_method.cpp
  skinning/blend_skinning.cpp
  skinning/reference_skinning.cpp
  skinning/scalar_skinning.cpp
  skinning/packed_skin.cpp
  skinning/dual_quaternion.cpp
  skinning/thread_pool.cpp
  skinning/fast_skinning.cpp
  skinning/kernels/kernels_sse2.cpp
  skinning/kernels/kernels_avx2.cpp
  skinning/kernels/kernels_avx512.cpp
  skinning/random_rig.cpp
  skinning/stream_triad.cpp
  skinning/cor_method.cpp
  skinning/cor_centers.cpp
  skinning/mush_method.cpp
  skinning/delta_mush.cpp
  skinning/folded_delta_mush.cpp
  skinning/tube_rig.cpp
)
# The CoR precomputation's inner loop is a reduction with a clamp: let OpenMP's simd pragma
# vectorize the reduction (no OpenMP runtime is linked; -fopenmp-simd only honors the
# pragma), and -fno-trapping-math the clamp (nothing here relies on floating-point traps).
set_source_files_properties(skinning/cor_centers.cpp PROPERTIES COMPILE_OPTIONS "-fopenmp-simd;-fno-trapping-math")
# The folded delta mush's per-frame loops are written lane by lane for OpenMP's simd pragma
# (-fopenmp-simd honors the pragma, no runtime), with its own per-instruction-set copies;
# -fno-math-errno lets sqrt be one instruction (nothing here reads errno).
set_source_files_properties(skinning/folded_delta_mush.cpp PROPERTIES COMPILE_OPTIONS "-fopenmp-simd;-fno-trapping-math;-fno-math-errno")
