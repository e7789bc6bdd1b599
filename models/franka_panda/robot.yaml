# The robot as a scenario fragment: what `ikbench bench franka_panda` and `ikbench place franka_panda` start from, and
# what makes this folder a robot (the report and the tests find robots by this file).
model: scene.xml
urdf: franka_panda.urdf   # for the KDL peers
site: ee
H: [1, 1, 1, 1, 0.1, 0.1, 0.1]   # eq. 5: 1 on the arm joints, 0.1 on the wrist's
solver_params:
  kdl:
    base: base_link
    tip: flange
