# ikb::kdl_peers — Orocos KDL's velocity IK solvers (kdl-pinv, kdl-wdls, kdl-nso) behind
# ikb::Solver, on a chain built from the URDF by kdl_parser. The find_package calls for
# orocos_kdl, kdl_parser and urdfdom are in the top-level CMakeLists.txt (tests use them too).
add_library(ikb_kdl_peers src/kdl_peers.cpp src/kdl_position.cpp)
add_library(ikb::kdl_peers ALIAS ikb_kdl_peers)
target_include_directories(ikb_kdl_peers PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_include_directories(ikb_kdl_peers SYSTEM PUBLIC ${orocos_kdl_INCLUDE_DIRS}
  PRIVATE ${kdl_parser_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})
# The public header names KDL::Chain, KDL::JntArray and KDL::Twist: orocos-kdl is PUBLIC.
target_link_libraries(ikb_kdl_peers PUBLIC ikb::solvers ${orocos_kdl_LIBRARIES}
  PRIVATE ${kdl_parser_LIBRARIES} ${urdfdom_LIBRARIES} ikb::options)
