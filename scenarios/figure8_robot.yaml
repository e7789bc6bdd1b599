# The paper's section 5, "the real robot": the scenario of figure8.yaml, but the KUKA LWR is
# simulated (MuJoCo physics, gravity, joint damping) and follows the joint positions integrated
# from the solver's θ̇ (eq. 32) with its joint-position servos (gains in
# models/kuka_lwr/scene.xml) and internal gravity compensation, as the robot does in
# joint-position mode. The solver sees the measured θ plus encoder noise.
#   noise_std: 1e-4 rad (≈ 0.006°, the order of an LWR joint sensor's resolution; chosen).
#   delay_steps: 0 (the command reaches the servos within the same 1 ms FRI cycle).
#   substeps: 1 (physics timestep = dt = 1 ms, the scene's timestep).
extends: figure8.yaml
mode: dynamic
dynamic:
  noise_std: 1.0e-4   # rad
  delay_steps: 0      # control steps
  substeps: 1         # mj_step per control step
