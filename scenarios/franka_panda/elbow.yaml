# The Franka Emika Panda on `elbow` (issue 9, singular paths): the same ray as reach.yaml, but only to
# 0.1 mm inside the stretched reach R = 0.8579 m and back, so the target stays reachable and the
# solution passes the fully stretched elbow (the arm's singular configuration) at t = 4 s.
#   to: 0.85779 m from the shoulder (R - 0.101 mm); tests/singular_paths_test.cpp checks it.
extends: reach.yaml
name: franka_panda_elbow
trajectory:
  type: line
  from: [0.0, 0.42, 0.52]   # m
  to: [0.0, 0.78363, 0.6819]     # m
  period: 8        # s
