# ikb::trajectories — the desired paths r_d(t) a scenario's `trajectory.type` picks, one file per
# type in src/ plus the catalog (src/catalog.cpp). Core and Eigen only.
# Every src/*.cpp: a new type is its file plus its line in src/catalog.cpp, nothing here.
file(GLOB ikb_trajectory_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ikb_trajectories ${ikb_trajectory_sources})
add_library(ikb::trajectories ALIAS ikb_trajectories)
target_include_directories(ikb_trajectories PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(ikb_trajectories PUBLIC ikb::core Eigen3::Eigen PRIVATE ikb::options)
ikb_precompile(ikb_trajectories ${IKB_PCH_EIGEN})
