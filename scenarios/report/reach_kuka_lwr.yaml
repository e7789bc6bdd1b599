# `ikbench report`, "Robust to singularities?": every solver of `ikbench list` on
# ../kuka_lwr/reach.yaml (5 cm beyond the stretched reach and back). 10 cases -> data/reach_kuka_lwr/.
scenario: ../kuka_lwr/reach.yaml
grid:
  solver: [all]   # every solver of `ikbench list`, plug-ins included
