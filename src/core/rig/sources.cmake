# core/rig: what a character is: skeleton, mesh, weights, materials, the rig linter.
# Paths are relative to src/core. A new file here: one line.
target_sources(marionette_core PRIVATE
  rig/skeleton.cpp
  rig/mesh.cpp
  rig/skin_weights.cpp
  rig/character.cpp
  rig/rig_check.cpp
  rig/uv_seams.cpp
)
