# tests: a kinematic run on a URDF without <inertial> (tests/urdf_robot_test.cpp): H: identity,
# a small circle in front of the arm.
robot: no_inertia.urdf
ee_link: tool
duration: 2
dt: 0.001
H: identity
initial_posture: [0, 0.6, 0.8]
approach: {duration: 1}
trajectory: {type: circle, center: [0.6, 0, 0.65], radius: 0.04, normal: [1, 0, 0]}
solvers: [dls]
