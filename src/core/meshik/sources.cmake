# core/meshik: mesh-based inverse kinematics (Sumner et al. 2005), docs/mesh-ik.md.
# Paths are relative to src/core. A new file here: one line.
target_sources(marionette_core PRIVATE
  meshik/rotation_log.cpp
  meshik/gradient_operator.cpp
  meshik/deformation_features.cpp
  meshik/feature_space.cpp
  meshik/constraint_regions.cpp
  meshik/sparse_cholesky.cpp
  meshik/meshik_solver.cpp
  meshik/example_sources.cpp
  meshik/handles_file.cpp
  meshik/vertex_picking.cpp
  meshik/meshik_session.cpp
)
