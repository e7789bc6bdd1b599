# `ikbench report`, "Robust to singularities?": every solver of `ikbench list` on
# ../ur5e/elbow.yaml (to 0.1 mm inside the stretched reach and back: through the stretched elbow). 10 cases -> data/elbow_ur5e/.
scenario: ../ur5e/elbow.yaml
grid:
  solver: [all]   # every solver of `ikbench list`, plug-ins included
