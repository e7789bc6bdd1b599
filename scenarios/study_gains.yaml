# A 10 000-case study of the paper's network: how its tracking error and kinetic energy depend on
# the network gain γ, the limit gain μp, the tracking gain g and the path's rate k. Each case is
# 5 s of the figure-eight (after the 2 s approach) with qp-pdnn; traces off.
#   ikbench sweep scenarios/study_gains.yaml --jobs 2      # -> out/study_gains/sweep.csv
scenario: figure8.yaml
duration: 5
trace: none
grid:
  trajectory.k: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
  tracking_gain: [0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50]
  solver_params.qp-pdnn.gamma: [10, 20, 50, 100, 200, 300, 500, 700, 850, 950]
  mu_p: [1, 2, 5, 10, 15, 20, 25, 30, 40, 50]
  solver: [qp-pdnn]
