# The paper's scenario with qp-pdnn tuned to remove its lag: γ = 500 and 10 Euler steps of the
# network per control step (network time runs 10× faster than the control clock). With the
# paper's γ = 50 and one step, u relaxes with a time constant of ~1/(γσ) and trails the target.
# (γ = 1000 with one Euler step is unstable: γΔt is past Euler's stability limit for eq. 17.)
extends: figure8.yaml
solvers: [qp-pdnn, qp-exact, dls]
solver_params:
  qp-pdnn:
    gamma: 500
    iterations: 10
    integrator: euler
