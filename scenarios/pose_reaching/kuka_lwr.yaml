# The pose-reaching benchmark on the kuka_lwr (scripts/pose_reaching.sh): every solver of `ikbench list`,
# the position solvers and every velocity solver through the driver, on ../kuka_lwr/pose_reaching.yaml
# (TRAC-IK's protocol: 10 000 queries, 1e-5 per axis, 5 ms). The rates and times are wall-clock
# figures: they are in sweep_timing.csv.
scenario: ../kuka_lwr/pose_reaching.yaml
grid:
  solver: [bounded-lm, kdl-nr-jl, kdl-lma, qp-pdnn, qp-exact, dls, pinv, transpose, rtk, nullspace-ke, kdl-pinv, kdl-wdls, kdl-nso]
