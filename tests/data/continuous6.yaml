# tests: a small circle on tests/data/continuous6.urdf (continuous joints 1, 4 and 6).
robot: continuous6.urdf
ee_link: tool0
duration: 2
H: identity
initial_posture: [0, -1.2, 1.4, -1.8, -1.57, 0]
trajectory: {type: circle, centre: [0.45, 0.24, 0.45], radius: 0.04, normal: [1, 0, 0]}
solvers: [dls, qp-exact, qp-pdnn, kdl-wdls]
