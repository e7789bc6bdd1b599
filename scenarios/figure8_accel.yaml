# Section 3 of the paper: the acceleration-level QP (eqs. 20-26), min ½θ̈ᵀθ̈ s.t. Jθ̈ = r̈ − J̇θ̇,
# with PD tracking and the bounds of eq. 26, integrated twice. Gains and θ̈ limits are chosen
# here (the paper gives none): ω = 10 rad/s critically damped; θ̈⁺ = 10 rad/s² on every joint.
# Finding: with these values the bounds of eq. 26 do not keep the joints inside their limits
# (braking from ~2 rad/s at 10 rad/s² needs ~0.2 rad, more than ηp leaves), so joints overshoot
# by up to ~10° and qp-exact reports `infeasible` on those steps.
extends: figure8.yaml
level: acceleration
solvers: [qp-exact, qp-pdnn]
solver_params:
  qp-pdnn:
    iterations: 20   # one network step per control step lags far behind at this level
acceleration:
  kp: 100
  kd: 20
  mu_p: 20
  eta_p: 0.9
  mu_v: 20
  limit: [10, 10, 10, 10, 10, 10, 10]
