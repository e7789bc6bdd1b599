# ikb::sim — the thin MuJoCo layer: model, per-run data, kinematics, Jacobians, inertia.
add_library(ikb_sim src/arm_reach.cpp src/chain_kinematics.cpp src/model_cache.cpp src/robot_model.cpp src/robot_data.cpp
  src/urdf_robot.cpp src/model_chain.cpp)
add_library(ikb::sim ALIAS ikb_sim)
target_include_directories(ikb_sim PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(ikb_sim PUBLIC ikb::core mujoco::mujoco Eigen3::Eigen PRIVATE ikb::options ${urdfdom_LIBRARIES})
target_include_directories(ikb_sim SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
ikb_precompile(ikb_sim <mujoco/mujoco.h> ${IKB_PCH_EIGEN})
