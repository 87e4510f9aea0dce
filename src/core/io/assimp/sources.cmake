# core/io/assimp: FBX, Collada and Assimp's other formats, read with Debian's libassimp-dev.
# Paths are relative to src/core. A new file here: one line.
target_sources(marionette_core PRIVATE
  io/assimp/assimp_reader.cpp
  io/assimp/assimp_animations.cpp
  io/assimp/assimp_axes.cpp
  io/assimp/assimp_format.cpp
)
find_package(assimp REQUIRED)
target_link_libraries(marionette_core PRIVATE assimp::assimp)
