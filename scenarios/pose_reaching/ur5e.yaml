# The pose-reaching benchmark on the ur5e (scripts/pose_reaching.sh): every solver, the position
# solvers and every velocity solver through the driver (`solver: [all]`), on ../ur5e/pose_reaching.yaml
# (TRAC-IK's protocol: 10 000 queries, 1e-5 per axis, 5 ms). The rates and times are wall-clock
# figures: they are in sweep_timing.csv.
scenario: ../ur5e/pose_reaching.yaml
grid:
  solver: [all]   # the position solvers, then every velocity solver (plug-ins given with --plugin too)
