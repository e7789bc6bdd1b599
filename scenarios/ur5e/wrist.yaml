# The Universal Robots UR5e on `wrist` (issue 9, singular paths; pose task): the flange holds its position and turns
# about the wrist joint's axis and back, so the exact solution passes the wrist alignment of
#   joint 5: theta5 = 0 puts joints 4 and 6 on one line.
# How the path was chosen:
#   initial_posture: [-1.8244, -1.5891, 1.8634, -1.7070, -0.5, 0]: the figure-eight posture (figure8.yaml) with theta5 = -0.5 rad
#     instead of -1.7256;
#   trajectory: a `line` with from = to = the flange there (so nothing to approach: approach 0 s),
#     orientation: axis = joint 5's axis at the start (world); angle +1 rad, one cycle in 8 s = T (at rest at both ends).
#   Verified with qp-exact (tests/singular_paths_test.cpp, WristScenario, prints these):
#     theta5 -0.5 -> +0.5 -> -0.5 (crosses 0 twice); sigma_min 0.126 -> 6.9e-6 at t = 6.0 s.
#   Six joints, square pose task: a true singularity (rank 5 at theta5 = 0).
# Every solver of `ikbench list`; dt, g, mu_p, H as in figure8.yaml.
extends: figure8.yaml
name: ur5e_wrist
task: pose
duration: 8        # s
approach:
  duration: 0      # the path starts at the flange: nothing to approach
initial_posture: [-1.8244, -1.5891, 1.8634, -1.7070, -0.5, 0.0]   # rad
trajectory:
  type: line       # from = to: the flange holds its position
  from: [-0.097751, 0.502535, 0.420172]   # m
  to: [-0.097751, 0.502535, 0.420172]     # m
  period: 8        # s
  orientation:
    axis: [0.248505, 0.958799, -0.137658]
    frame: world
    angle: 1.0      # rad
    period: 8      # s
solvers: [all]   # every solver of `ikbench list`, plug-ins included
