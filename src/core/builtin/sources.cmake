# core/builtin: characters made in code.
# Paths are relative to src/core. A new file here: one line.
target_sources(marionette_core PRIVATE
  builtin/generalized_cylinder.cpp
  builtin/humanoid.cpp
  builtin/builtin_characters.cpp
  builtin/joint_layout.cpp
  builtin/automatic_skin.cpp
  builtin/quadruped.cpp
  builtin/desk_lamp.cpp
  builtin/builtin_limits.cpp
  builtin/builtin_texture.cpp
)
