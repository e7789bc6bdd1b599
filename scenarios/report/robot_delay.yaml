# `ikbench report`, the robot-mode verdict: qp-pdnn and dls on the LWR's published joint-impedance
# servo (../figure8_robot_lwr.yaml, whose stiffness, damping, delay and noise are estimates) with
# 0 to 4 FRI cycles of command delay, beside the kinematic runs: where robot/kinematic Δr crosses
# the paper's "close" (1.1). 10 cases -> data/robot_delay/sweep.csv.
scenario: ../figure8_robot_lwr.yaml
grid:
  dynamic.delay_steps: [0, 1, 2, 3, 4]
  solver: [qp-pdnn, dls]
