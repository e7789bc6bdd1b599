# `ikbench report`, "Robust to singularities?": every solver of `ikbench list` on
# ../kuka_iiwa14/reach.yaml (5 cm beyond the stretched reach and back). 10 cases -> data/reach_kuka_iiwa14/.
scenario: ../kuka_iiwa14/reach.yaml
grid:
  solver: [qp-pdnn, qp-exact, dls, pinv, transpose, rtk, nullspace-ke, kdl-pinv, kdl-wdls, kdl-nso]
