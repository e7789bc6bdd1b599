# `ikbench report`, the robot-mode verdict: qp-pdnn and dls on the LWR's published joint-impedance
# servo (../figure8_robot_lwr.yaml, whose stiffness, damping, delay and noise are estimates) with
# the servo 1, 4 and 16 times as stiff (damping × √ of it: the same normalised damping) and 0 or 2
# FRI cycles of command delay (the scene's own, 1 cycle, is the report's main robot run): where
# robot/kinematic Δr crosses the paper's "close" (1.1). 12 cases -> data/robot_servo/sweep.csv.
scenario: ../figure8_robot_lwr.yaml
grid:
  dynamic.stiffness_scale: [1, 4, 16]
  dynamic.delay_steps: [0, 2]
  solver: [qp-pdnn, dls]
