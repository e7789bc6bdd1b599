# The paper's scenario with H = M(θ), MuJoCo's joint-space inertia at every step: the QP then
# minimises the true kinetic energy instead of the paper's diagonal stand-in.
extends: figure8.yaml
H: mass
