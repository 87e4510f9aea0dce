# core/anim: clips sampled into poses (the sampling job), their interpolation, retargeting.
# Paths are relative to src/core. A new file here: one line.
target_sources(marionette_core PRIVATE
  anim/rotation_chart.cpp
  anim/track_segment.cpp
  anim/clip_check.cpp
  anim/clip_evaluation.cpp
  anim/sampling_job.cpp
  anim/joint_map.cpp
  anim/retarget.cpp
  anim/scene_player.cpp
  anim/clip_edit.cpp
)
