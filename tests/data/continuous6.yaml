# tests: a small circle on tests/data/continuous6.urdf (continuous joints 1, 4 and 6).
robot: continuous6.urdf
ee_link: tool0
duration: 2
H: identity
initial_posture: [-2.0873, -1.833, 2.0422, -1.9811, -0.551, 0.0]   # rad: the flange about 5 cm from r_d(0)
trajectory: {type: circle, center: [0.45, 0.24, 0.45], radius: 0.04, normal: [1, 0, 0]}
solvers: [dls, qp-exact, qp-pdnn, kdl-wdls]
