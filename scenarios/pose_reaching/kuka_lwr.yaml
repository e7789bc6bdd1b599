# The pose-reaching benchmark on the kuka_lwr (scripts/pose_reaching.sh): every solver, the position
# solvers and every velocity solver through the driver (`solver: [all]`), on ../kuka_lwr/pose_reaching.yaml
# (TRAC-IK's protocol: 10 000 queries, 1e-5 per axis, 5 ms). The rates and times are wall-clock
# figures: they are in sweep_timing.csv.
scenario: ../kuka_lwr/pose_reaching.yaml
grid:
  solver: [all]   # the position solvers, then every velocity solver (plug-ins given with --plugin too)
