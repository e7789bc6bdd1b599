# The pose-reaching benchmark on the franka_panda (scripts/pose_reaching.sh): every solver of `ikbench list`,
# the position solvers and every velocity solver through the driver, on ../franka_panda/pose_reaching.yaml
# (TRAC-IK's protocol: 10 000 queries, 1e-5 per axis, 5 ms). The rates and times are wall-clock
# figures: they are in sweep_timing.csv.
scenario: ../franka_panda/pose_reaching.yaml
grid:
  solver: [bounded-lm, kdl-nr-jl, kdl-lma, qp-pdnn, qp-exact, dls, pinv, transpose, rtk, nullspace-ke, kdl-pinv, kdl-wdls, kdl-nso]
