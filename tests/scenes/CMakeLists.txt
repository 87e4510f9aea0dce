# Scenes: scene files read and written, instances sharing their characters, layouts; and
# (with the GUI layers) floor shadows, reflections and placements checked in real pixels.
marionette_add_gtest(scene_tests
  SOURCES
    scene_file_test.cpp
    scene_loader_test.cpp
  LIBS marionette_core)

if(MARIONETTE_GUI)
  marionette_add_gtest(scene_render_tests SOURCES scene_render_test.cpp LIBS marionette_render)
  # The viewer's Scene tool through the Tool interface (no window).
  marionette_add_gtest(scene_tool_tests SOURCES scene_tool_test.cpp LIBS marionette_app)
  # `render S.scene`, `render M1 M2`, the floor switches and bad scenes, end to end.
  marionette_add_shell_test(scene_cli_end_to_end ${CMAKE_CURRENT_SOURCE_DIR}/scene_cli_test.sh)
  # `render S.scene -o OUT.mp4|.gif|%04d.png`: instances playing their clips at their offsets.
  marionette_add_shell_test(scene_video_end_to_end ${CMAKE_CURRENT_SOURCE_DIR}/scene_video_test.sh)
endif()
