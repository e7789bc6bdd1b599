# smaller figure-eight: both solvers reach joint 4's +120° limit (QP avoids it smoothly, DLS stops
# at its clamp) — used for Fig. 9 (`ikbench report`, data/limit/).
extends: figure8.yaml
name: figure8_limit
trajectory:
  A: 0.3           # m (the paper's 0.5 m otherwise)
