# The paper's scenario with the pose task (m = 6): the flange also holds its initial orientation
# (orientation error as a rotation vector, same gain g).
extends: figure8.yaml
task: pose
