# Animation: interpolation, the sampling job, clip files (.keys, BVH), retargeting.
marionette_add_gtest(anim_tests
  SOURCES
    interpolation_test.cpp
    sampling_job_test.cpp
    keys_file_test.cpp
    bvh_reader_test.cpp
    retarget_test.cpp
    clip_edit_test.cpp
  LIBS marionette_core)
# Its own binary: it replaces operator new to count allocations.
marionette_add_gtest(anim_allocation_tests SOURCES sampling_allocation_test.cpp LIBS marionette_core)

# Videos (src/video, built with the GUI layers): read back through libavformat.
if(TARGET marionette_video)
  pkg_check_modules(LIBAV_TEST REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil)
  marionette_add_gtest(video_tests SOURCES video_writer_test.cpp LIBS marionette_video PkgConfig::LIBAV_TEST)
endif()

# The command line end to end (keys, BVH, retarget, videos through ffprobe).
if(MARIONETTE_GUI)
  marionette_add_shell_test(anim_cli_end_to_end ${CMAKE_CURRENT_SOURCE_DIR}/anim_cli_test.sh
    ENV ANIM_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data)
endif()
