# tests: the paper's figure-eight on tests/data/tree_gripper.urdf (a 7-joint arm with a side
# branch and a mimic gripper), every solver, and pose reaching on the same robot.
extends: ../../scenarios/figure8.yaml
name: tree_gripper
robot: tree_gripper.urdf
ee_link: flange
fixed_joints: {finger_left: 0.02}
duration: 2
initial_posture: [1.5708, 0.0696, 0.0, -1.9231, 0.0, -0.9414, 0.0]   # rad: the flange about 1.5 cm from r_d(0)
