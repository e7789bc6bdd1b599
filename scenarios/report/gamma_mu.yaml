# `ikbench report`, the automatic tuning the paper proposes: a γ × μp grid search of qp-pdnn's Δr
# (one Euler step per control step, as in the paper; large γ is unstable or diverges).
# 35 cases -> data/gamma_mu/sweep.csv.
scenario: ../figure8.yaml
grid:
  solver: [qp-pdnn]
  solver_params.qp-pdnn.gamma: [10, 25, 50, 100, 200, 500, 1000]
  mu_p: [5, 10, 25, 50, 100]
