# The KUKA LBR iiwa 14 R820 on `wrist` (issue 9, singular paths; pose task): the flange holds its position and turns
# about the wrist joint's axis and back, so the exact solution passes the wrist alignment of
#   joint 6: theta6 = 0 puts joints 5 and 7 on one line.
# How the path was chosen:
#   initial_posture: [1.5708, 0.0449, 0, -1.6403, 0, 0.5, 0]: the figure-eight posture (figure8.yaml) with theta6 = +0.5 rad
#     instead of 1.0155 (arm in the y-z plane, joints 2, 4, 6 parallel to the world x axis);
#   trajectory: a `line` with from = to = the flange there (so nothing to approach: approach 0 s),
#     orientation: axis = joint 6's axis at the start, world -x; angle -1 rad, one cycle in 8 s = T (at rest at both ends).
#   Verified with qp-exact (tests/singular_paths_test.cpp, WristScenario, prints these):
#     theta6 0.5 -> -0.81 -> 0.5 (crosses 0 twice); sigma_min 0.130 -> 0.0042 at t = 6.3 s.
#   The 7-joint arm keeps rank 6 at theta6 = 0 through its redundancy: near-singular, not singular.
# Every solver of `ikbench list`; dt, g, mu_p, H as in figure8.yaml.
extends: figure8.yaml
name: kuka_iiwa14_wrist
task: pose
duration: 8        # s
approach:
  duration: 0      # the path starts at the flange: nothing to approach
initial_posture: [1.5708, 0.0449, 0.0, -1.6403, 0.0, 0.5, 0.0]   # rad
trajectory:
  type: line       # from = to: the flange holds its position
  from: [0.0, 0.519194, 0.66128]   # m
  to: [0.0, 0.519194, 0.66128]     # m
  period: 8        # s
  orientation:
    axis: [-1, 0, 0]
    frame: world
    angle: -1.0      # rad
    period: 8      # s
solvers: [all]   # every solver of `ikbench list`, plug-ins included
