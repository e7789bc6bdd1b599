# `ikbench report`, "Robust to singularities?": every solver of `ikbench list` on
# ../kuka_lwr/elbow.yaml (to 0.1 mm inside the stretched reach and back: through the stretched elbow). 10 cases -> data/elbow_kuka_lwr/.
scenario: ../kuka_lwr/elbow.yaml
grid:
  solver: [all]   # every solver of `ikbench list`, plug-ins included
