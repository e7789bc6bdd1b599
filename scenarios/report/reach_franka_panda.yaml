# `ikbench report`, "Robust to singularities?": every solver of `ikbench list` on
# ../franka_panda/reach.yaml (5 cm beyond the stretched reach and back). 10 cases -> data/reach_franka_panda/.
scenario: ../franka_panda/reach.yaml
grid:
  solver: [all]   # every solver of `ikbench list`, plug-ins included
