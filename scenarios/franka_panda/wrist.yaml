# The Franka Emika Panda on `wrist` (issue 9, singular paths; pose task): the flange holds its position and turns
# about the wrist joint's axis and back, so the exact solution passes the wrist alignment of
#   joint 6: theta6 = pi makes joints 5 and 7 parallel (0.088 m apart: the Panda's wrist
#   is not spherical, so it is no rank loss; theta6 = 0, the other alignment, is at its lower limit -0.0175).
# How the path was chosen:
#   initial_posture: [1.5708, -0.4334, 0, -2.2814, 0, 2.8416, 0.785]: the figure-eight posture (figure8.yaml) with
#     theta6 = pi - 0.3 rad instead of 1.8286;
#   trajectory: a `line` with from = to = the flange there (so nothing to approach: approach 0 s),
#     orientation: axis = joint 6's axis at the start, world x; angle 0.5 rad (0.8 drove theta6 to its upper limit 3.7525), one cycle in 8 s = T (at rest at both ends).
#   Verified with qp-exact (tests/singular_paths_test.cpp, WristScenario, prints these):
#     theta6 2.84 -> 3.52 -> 2.84 (crosses pi twice); sigma_min 0.198 -> 0.091 at t = 4.8 s.
#   Parallel but offset wrist axes: sigma_min halves, no more.
# Every solver of `ikbench list`; dt, g, mu_p, H as in figure8.yaml.
extends: figure8.yaml
name: franka_panda_wrist
task: pose
duration: 8        # s
approach:
  duration: 0      # the path starts at the flange: nothing to approach
initial_posture: [1.5708, -0.4334, 0.0, -2.2814, 0.0, 2.8416, 0.785]   # rad
trajectory:
  type: line       # from = to: the flange holds its position
  from: [0.0, 0.471769, 0.644049]   # m
  to: [0.0, 0.471769, 0.644049]     # m
  period: 8        # s
  orientation:
    axis: [1, 0, 0]
    frame: world
    angle: 0.5      # rad
    period: 8      # s
solvers: [all]   # every solver of `ikbench list`, plug-ins included
