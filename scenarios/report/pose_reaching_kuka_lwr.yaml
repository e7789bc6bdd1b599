# `ikbench report`, "Pose reaching": ../kuka_lwr/pose_reaching.yaml (TRAC-IK's protocol) with 1000 of
# its 10 000 queries, ikbench's position solver, KDL's two and qp-exact through the driver.
# 4 cases -> data/pose_reaching_kuka_lwr/. scripts/pose_reaching.sh runs all 10 000 with every solver.
scenario: ../kuka_lwr/pose_reaching.yaml
grid:
  solver: [bounded-lm, kdl-nr-jl, kdl-lma, qp-exact]
  pose_reaching.samples: [1000]
