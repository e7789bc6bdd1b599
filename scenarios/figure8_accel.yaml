# Section 3 of the paper: the acceleration-level QP (eqs. 20-26), min ½θ̈ᵀθ̈ s.t. Jθ̈ = r̈ − J̇θ̇,
# with PD tracking and the bounds of eq. 26, integrated twice. Gains and θ̈ limits are chosen
# here (the paper gives none): ω = 10 rad/s critically damped; θ̈⁺ = 10 rad/s² on every joint.
extends: figure8.yaml
level: acceleration
solvers: [qp-pdnn]
acceleration:
  kp: 100
  kd: 20
  mu_p: 20
  eta_p: 0.9
  mu_v: 20
  limit: [10, 10, 10, 10, 10, 10, 10]
