# The Universal Robots UR5e on `elbow` (issue 9, singular paths): the same ray as reach.yaml, but only to
# 0.1 mm inside the stretched reach R = 0.9689 m and back, so the target stays reachable and the
# solution passes the fully stretched elbow (the arm's singular configuration) at t = 4 s.
#   to: 0.96882 m from the shoulder (R - 0.108 mm); tests/singular_paths_test.cpp checks it.
extends: reach.yaml
name: ur5e_elbow
trajectory:
  type: line
  from: [0.0, 0.47, 0.37]   # m
  to: [0.0, 0.88629, 0.55378]     # m
  period: 8        # s
