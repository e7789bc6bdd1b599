# `ikbench report`, "Pose reaching": ../ur5e/pose_reaching.yaml (TRAC-IK's protocol) with 1000 of
# its 10 000 queries, ikbench's position solver, KDL's two and qp-exact through the driver.
# 4 cases -> data/pose_reaching_ur5e/. scripts/pose_reaching.sh runs all 10 000 with every solver.
scenario: ../ur5e/pose_reaching.yaml
grid:
  solver: [bounded-lm, kdl-nr-jl, kdl-lma, qp-exact]
  pose_reaching.samples: [1000]
