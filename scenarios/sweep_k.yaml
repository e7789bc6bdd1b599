# Δr against k (the paper's fig. 8 and beyond): the figure-eight at 10 speeds, k = 0.1..1.0 1/s,
# with the paper's PDNN, the exact QP and DLS. 30 cases of 60 s each.
#   ikbench sweep scenarios/sweep_k.yaml --jobs 2     # -> out/sweep_k/sweep.csv
scenario: figure8.yaml
duration: 60
grid:
  trajectory.k: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
  solver: [qp-pdnn, qp-exact, dls]
