# `ikbench report`: Δt sensitivity of qp-pdnn's network integration, Euler (eq. 19) vs RK4.
# 10 cases -> data/dt/sweep.csv.
scenario: ../figure8.yaml
grid:
  solver: [qp-pdnn]
  dt: [0.0005, 0.001, 0.002, 0.004, 0.008]
  solver_params.qp-pdnn.integrator: [euler, rk4]
