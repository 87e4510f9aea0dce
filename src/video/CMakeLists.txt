# marionette_video: rendered frames to MP4 (H.264), GIF and numbered PNGs through FFmpeg's
# libraries. Takes RGBA bytes: no GL, no window.
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)

add_library(marionette_video STATIC
  video_writer.cpp
  muxer.cpp
  mp4_encoder.cpp
  palette.cpp
  gif_encoder.cpp
  png_frames_encoder.cpp
)
target_include_directories(marionette_video PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(marionette_video PUBLIC marionette_core PRIVATE PkgConfig::LIBAV)
