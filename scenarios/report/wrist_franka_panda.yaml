# `ikbench report`, "Robust to singularities?": every solver of `ikbench list` on
# ../franka_panda/wrist.yaml (pose task, the flange turned through the wrist alignment and back). 10 cases -> data/wrist_franka_panda/.
scenario: ../franka_panda/wrist.yaml
grid:
  solver: [all]   # every solver of `ikbench list`, plug-ins included
