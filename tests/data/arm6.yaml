# The test arm of tests/data/arm6.urdf, given by its URDF alone (the user's-own-robot path):
# ikbench generates the MuJoCo scene, reads the limits (position and velocity) with urdfdom, and
# the KDL peers build their chain from the same file (root base_link -> ee_link + ee_offset).
# Keys not set here take their defaults (the paper's: dt 1 ms, g = 0.2, mu_p = 25).
# A short circle 4 cm from the flange at the initial posture (0.479, 0.159, 0.678) m.
name: arm6_circle
robot: arm6.urdf
ee_link: tool_link
ee_offset: [0, 0, 0.02]   # m, in tool_link's frame
H: identity
initial_posture: [0.3, 0.4, 0.8, 0.6, 0.2, 0.3]   # rad
duration: 4
approach: {duration: 1}
trajectory:
  type: circle
  center: [0.44, 0.15, 0.62]   # m
  radius: 0.06                  # m
  normal: [0, 0, 1]
  rate: 1.5                     # rad/s
solvers: [qp-pdnn, dls]
