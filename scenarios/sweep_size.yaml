# The figure-eight at three sizes, A and D scaled together (a joint dimension: `size` is no scenario
# key, each of its values sets the keys it maps), times two solvers: 6 cases of 10 s.
scenario: figure8.yaml
duration: 10
grid:
  size:
    - {trajectory.A: 0.5, trajectory.D: 0.2}
    - {trajectory.A: 0.4, trajectory.D: 0.16}
    - {trajectory.A: 0.3, trajectory.D: 0.12}
  solver: [dls, qp-exact]
