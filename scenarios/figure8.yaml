# The paper's experiment (sections 4.2-4.3): the KUKA LWR's flange follows the figure-eight of
# eq. 29 for T = 60 s, position task (m = 3), tracking law eq. 30, kinematic integration eq. 32.
# Every value the paper states is used as stated; what it leaves open is chosen here:
#   dt: 1 ms, the KUKA FRI rate.
#   initial_posture: elbow bent, flange at (0, 0.47, 0.57) m, 4.2 cm from r_d(0) = (0, 0.5, 0.6).
#   approach: 2 s at constant velocity from there to r_d(0), before t = 0.
#   dls: lambda = threshold = 0.02 (a common DLS setting; the paper's are not given).
#   transpose: alpha = 2.25, the best of a scan over 1..20 (Δr 45 mm; 134 mm at alpha = 1).
name: figure8
model: ../models/kuka_lwr/scene.xml
urdf: ../models/kuka_lwr/kuka_lwr.urdf   # for the KDL peers
site: ee
dt: 0.001          # s
duration: 60       # s, T of eq. 31
seed: 1
initial_posture: [1.5708, -0.1342, 0.0, 1.6062, 0.0, -0.9773, 0.0]   # rad
approach:
  duration: 2.0    # s
trajectory:        # eq. 29
  type: figure_eight
  A: 0.5           # m
  C: 0.6           # m
  D: 0.2           # m
  k: 0.4           # 1/s
tracking_gain: 0.2 # g of eq. 30, 1/s
mu_p: 25           # eq. 10, 1/s
H: [1, 1, 1, 1, 0.1, 0.1, 0.1]   # eq. 5, diagonal
solvers: [qp-pdnn, dls]
solver_params:
  qp-pdnn:
    gamma: 50          # eq. 17, 1/s
    iterations: 1      # one network step per control step, as in the paper
    integrator: euler  # eq. 19
  dls:
    lambda: 0.02
    threshold: 0.02
  transpose:
    alpha: 2.25        # eq. 4
