# ikb tests — GoogleTest, discovered by ctest.
find_package(GTest REQUIRED)
include(GoogleTest)
# model_test.cpp checks the robot model against DH, KDL (through kdl_parser) and urdfdom;
# orocos_kdl, kdl_parser and urdfdom are found in the top-level CMakeLists.txt.

add_executable(ikb_tests
  alloc_counter.cpp
  bounds_test.cpp
  contract_test.cpp
  pdnn_test.cpp
  qp_exact_test.cpp
  dls_test.cpp
  velocity_solvers_test.cpp
  sim_test.cpp
  scenario_test.cpp
  end_to_end_test.cpp
  figure_eight_test.cpp
  cli_test.cpp
  model_test.cpp
  kdl_peers_test.cpp)
target_include_directories(ikb_tests SYSTEM PRIVATE
  ${orocos_kdl_INCLUDE_DIRS} ${kdl_parser_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})
target_link_libraries(ikb_tests PRIVATE ikb::runner ikb::kdl_peers ikb::sim ikb::solvers mujoco::mujoco
  ${kdl_parser_LIBRARIES} ${orocos_kdl_LIBRARIES} ${urdfdom_LIBRARIES} GTest::gtest_main ikb::options)
target_compile_definitions(ikb_tests PRIVATE
  IKB_SOURCE_DIR="${IKB_SOURCE_DIR}"
  IKB_MODELS_DIR="${IKB_SOURCE_DIR}/models"
  IKB_CLI="$<TARGET_FILE:ikbench>")
add_dependencies(ikb_tests ikbench)
gtest_discover_tests(ikb_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
