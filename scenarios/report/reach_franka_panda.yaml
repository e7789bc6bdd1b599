# `ikbench report`, "Robust to singularities?": every solver of `ikbench list` on
# ../franka_panda/reach.yaml (5 cm beyond the stretched reach and back). 10 cases -> data/reach_franka_panda/.
scenario: ../franka_panda/reach.yaml
grid:
  solver: [qp-pdnn, qp-exact, dls, pinv, transpose, rtk, nullspace-ke, kdl-pinv, kdl-wdls, kdl-nso]
