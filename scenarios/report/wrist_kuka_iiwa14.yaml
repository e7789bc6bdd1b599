# `ikbench report`, "Robust to singularities?": every solver of `ikbench list` on
# ../kuka_iiwa14/wrist.yaml (pose task, the flange turned through the wrist alignment and back). 10 cases -> data/wrist_kuka_iiwa14/.
scenario: ../kuka_iiwa14/wrist.yaml
grid:
  solver: [all]   # every solver of `ikbench list`, plug-ins included
