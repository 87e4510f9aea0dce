# core/io: files in and out, through the format registry (one folder per format).
# Paths are relative to src/core. A new file here: one line.
target_sources(marionette_core PRIVATE
  io/text_scanner.cpp
  io/atomic_file.cpp
  io/number_format.cpp
  io/pose_file.cpp
  io/asset_spec.cpp
  io/format_registry.cpp
  io/builtin_format.cpp
  io/course/course_format.cpp
  io/course/skel_reader.cpp
  io/course/attach_reader.cpp
  io/obj/obj_reader.cpp
  io/obj/obj_writer.cpp
  io/obj/obj_format.cpp
  io/keys/keys_file.cpp
  io/keys/keys_format.cpp
  io/bvh/bvh_reader.cpp
  io/bvh/bvh_format.cpp
  io/limits/limits_file.cpp
)
