# The KUKA LWR on `elbow` (issue 9, singular paths): the same ray as reach.yaml, but only to
# 0.1 mm inside the stretched reach R = 0.8680 m and back, so the target stays reachable and the
# solution passes the fully stretched elbow (the arm's singular configuration) at t = 4 s.
#   to: 0.86789 m from the shoulder (R - 0.107 mm); tests/singular_paths_test.cpp checks it.
extends: reach.yaml
name: kuka_lwr_elbow
trajectory:
  type: line
  from: [0.0, 0.47, 0.57]   # m
  to: [0.0, 0.75978, 0.72999]     # m
  period: 8        # s
