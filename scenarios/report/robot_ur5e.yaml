# `ikbench report`, "Every solver on every robot": every solver of `ikbench list` on
# ../ur5e/figure8.yaml (the LWR's row is solvers.yaml with H = paper). 10 cases -> data/robot_ur5e/.
scenario: ../ur5e/figure8.yaml
grid:
  solver: [qp-pdnn, qp-exact, dls, pinv, transpose, rtk, nullspace-ke, kdl-pinv, kdl-wdls, kdl-nso]
