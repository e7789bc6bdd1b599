# `ikbench report`, "Robust to singularities?": every solver of `ikbench list` on
# ../ur5e/wrist.yaml (pose task, the flange turned through the wrist alignment and back). 10 cases -> data/wrist_ur5e/.
scenario: ../ur5e/wrist.yaml
grid:
  solver: [all]   # every solver of `ikbench list`, plug-ins included
