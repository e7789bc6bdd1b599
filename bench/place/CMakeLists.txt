# ikb::place — where a robot's standard paths go (`ikbench place`, `ikbench bench`): its reach,
# a dexterous region sampled from seeded postures, each standard path fitted inside it, and start
# postures found by inverse kinematics. MuJoCo through ikb::sim; no runner.
add_library(ikb_place src/workspace.cpp src/standard_paths.cpp src/fit.cpp src/start_posture.cpp
  src/placement_text.cpp)
add_library(ikb::place ALIAS ikb_place)
target_include_directories(ikb_place PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(ikb_place PUBLIC ikb::sim ikb::solvers ikb::trajectories PRIVATE ikb::options)
ikb_precompile(ikb_place <mujoco/mujoco.h> ${IKB_PCH_EIGEN})
