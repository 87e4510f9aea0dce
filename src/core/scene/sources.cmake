# core/scene: instances of characters: placement, scene, bounds.
# Paths are relative to src/core. A new file here: one line.
target_sources(marionette_core PRIVATE
  scene/placement.cpp
  scene/instance.cpp
  scene/scene_bounds.cpp
  scene/triangle_bvh.cpp
  scene/picking.cpp
)
