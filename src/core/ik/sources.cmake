# core/ik: inverse kinematics. Each solver is one file with its make function and one line
# in ik_solvers.cpp (the table). Paths are relative to src/core. A new file here: one line.
target_sources(marionette_core PRIVATE
  ik/rotation_math.cpp
  ik/joint_limits.cpp
  ik/ik_chain.cpp
  ik/chain_pose.cpp
  ik/chain_solver.cpp
  ik/ik_solvers.cpp
  ik/two_bone.cpp
  ik/chain_unbend.cpp
  ik/ccd.cpp
  ik/fabrik.cpp
  ik/dls.cpp
)
