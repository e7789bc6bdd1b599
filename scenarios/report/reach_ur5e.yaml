# `ikbench report`, "Robust to singularities?": every solver of `ikbench list` on
# ../ur5e/reach.yaml (5 cm beyond the stretched reach and back). 10 cases -> data/reach_ur5e/.
scenario: ../ur5e/reach.yaml
grid:
  solver: [all]   # every solver of `ikbench list`, plug-ins included
