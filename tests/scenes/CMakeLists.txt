# Scenes: scene files read and written, instances sharing their characters, layouts; and
# (with the GUI layers) floor shadows, reflections and placements checked in real pixels.
marionette_add_gtest(scene_tests
  SOURCES
    scene_file_test.cpp
    scene_loader_test.cpp
  LIBS marionette_core)
