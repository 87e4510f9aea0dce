# core/psd: pose-space deformation (Lewis et al. 2000): .psd example files and the RBF
# corrections they give any skinning method. Paths are relative to src/core.
target_sources(marionette_core PRIVATE
  psd/psd_file.cpp
  psd/pose_space_deformer.cpp
)
