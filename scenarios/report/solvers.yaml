# `ikbench report`, beyond the paper: every solver of `ikbench list` on the paper's figure-eight
# with the paper's H and with H = M(θ) (the true kinetic energy). 20 cases -> data/solvers/sweep.csv.
scenario: ../figure8.yaml
grid:
  solver: [all]   # every solver of `ikbench list`, plug-ins included
  H: [paper, mass]
