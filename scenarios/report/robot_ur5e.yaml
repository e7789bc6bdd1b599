# `ikbench report`, "Every solver on every robot": every solver of `ikbench list` on
# ../ur5e/figure8.yaml (the LWR's row is solvers.yaml with H = paper). 10 cases -> data/robot_ur5e/.
scenario: ../ur5e/figure8.yaml
grid:
  solver: [all]   # every solver of `ikbench list`, plug-ins included
