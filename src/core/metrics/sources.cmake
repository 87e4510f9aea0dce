# core/metrics: what the deformers' artifacts measure (volume, regions, strain, areas,
# normals) and range-of-motion sweeps. Paths are relative to src/core. A new file here: one line.
target_sources(marionette_core PRIVATE
  metrics/mesh_parts.cpp
  metrics/deformation_metrics.cpp
  metrics/sweep.cpp
)
