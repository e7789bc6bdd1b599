# The Universal Robots UR5e on `reach` (issue 9, singular paths): a line from inside the workspace to 5 cm
# beyond the arm's reach and back, radially from the shoulder, so the arm stretches out
# (the stretched-elbow singularity) and the target is unreachable for part of the run.
#   shoulder = joint 2's anchor at q = 0: (0, 0, 0.1625) m; stretched reach R = 0.9689 m
#   (sim/arm_reach.hpp: the largest shoulder-to-flange distance within the joint ranges).
#   from: the flange at the figure-eight's initial posture, 0.5138 m from the shoulder;
#   to: on the same ray at R + 0.05 m. tests/singular_paths_test.cpp checks both against the model.
#   period 8 s = T: out (4 s) and back (4 s), at rest at both ends.
# Every solver of `ikbench list`; the rest (dt, g, mu_p, H, posture, approach) as in figure8.yaml.
extends: figure8.yaml
name: ur5e_reach
duration: 8        # s
trajectory:
  type: line
  from: [0.0, 0.47, 0.37]   # m
  to: [0.0, 0.9321, 0.574]     # m
  period: 8        # s
solvers: [all]   # every solver of `ikbench list`, plug-ins included
