# Pose reaching on the ur5e under TRAC-IK's protocol (docs/design.md "Pose reaching"): 10 000
# postures drawn uniformly within the joint limits (seed 1), each target the flange pose there;
# the full 6-D pose within 1e-5 on every axis (m and rad); at most 5 ms of wall time per query;
# every query seeded from the middle of the joint ranges. The robot, its URDF (for the KDL
# solvers) and the KDL chain are those of ./figure8.yaml.
extends: ./figure8.yaml
name: ur5e_pose_reaching
task: pose_reaching
pose_reaching:
  samples: 10000
  seed: 1
  position_tolerance: 1.0e-5     # m, |dx|, |dy|, |dz|
  orientation_tolerance: 1.0e-5  # rad, each component of the rotation vector
  tolerance: per_axis
  time_limit_s: 0.005
  seed_posture: mid
solvers: [bounded-lm, kdl-nr-jl, kdl-lma, qp-exact, dls]
