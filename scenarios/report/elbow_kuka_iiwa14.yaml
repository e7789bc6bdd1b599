# `ikbench report`, "Robust to singularities?": every solver of `ikbench list` on
# ../kuka_iiwa14/elbow.yaml (to 0.1 mm inside the stretched reach and back: through the stretched elbow). 10 cases -> data/elbow_kuka_iiwa14/.
scenario: ../kuka_iiwa14/elbow.yaml
grid:
  solver: [all]   # every solver of `ikbench list`, plug-ins included
