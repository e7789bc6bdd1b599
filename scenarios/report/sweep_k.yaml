# `ikbench report`, Fig. 8: Δr against k = 0.1..1.0 1/s for qp-pdnn and dls, kinematic (eq. 32)
# and dynamic (MuJoCo physics + servos). The dynamic cases use figure8_robot.yaml's settings:
# noise_std 1e-4 rad (a one-value grid key, unused in kinematic mode), delay_steps 0 and
# substeps 1 (the defaults). 40 cases of 60 s each -> data/sweep_k/sweep.csv.
scenario: ../figure8.yaml
duration: 60
grid:
  mode: [kinematic, dynamic]
  solver: [qp-pdnn, dls]
  trajectory.k: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
  dynamic.noise_std: [1.0e-4]
