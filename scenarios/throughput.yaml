# Sweep throughput (issue 11): the paper's kinematic 60 s figure-eight at 8 speeds with the
# paper's PDNN and DLS, traces off. 16 cases. Cases per CPU-second, old and new side by side:
#   /usr/bin/time -f '%U %S' ikbench sweep scenarios/throughput.yaml --jobs 1 --fresh --out DIR
scenario: figure8.yaml
duration: 60
trace: none
grid:
  trajectory.k: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8]
  solver: [qp-pdnn, dls]
