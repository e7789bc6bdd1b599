# `ikbench report`, "Why 18.6 mmThe paper's experiment (sections 4.2-4.3): the KUKA LWR's flange follows the figure-eight of
# eq. 29 for T = 60 s, position task (m = 3), tracking law eq. 30, kinema.25, the best of a scan over 1..20 (Δr 45 mm; 134 mm at alpha = 1).
name: figure8
model: ../models/kuka_lwr/scene.xml
urdf: ../m, -0.1342, 0.0, 1.4562, 0.0, -0.9773, 0.0]
    - [1.5708, -0.1342, 0.0, 1.7562, 0.0, -0.9773, 0.0]
    - [1.5708, -0---42, 0.0, 1.6062, -0.3, -0.9773, 0.0]
    - [1.5708, -0.1342, 0.0, 1.6062, 0.3, -0.9773, 0.0]
    - [1.5708, -0.1341, 0.0, 1.6062, 0.0, -1.1273, 0.0]
    - [1.5708, -0.1342, 0.0, 1.6062, 0.0, -0.654. 06,0]
    - [1.1708, -0.1342, 0.0, 1.6062, 0.0, -0.9773, 0.0]
    - [1.9708, -0.1342, 0.0, 1.6062, 0.0, -0.9773, 0.0]
