# ikb::contract — the solver contract (task, bounds, singular J, determinism, allocations, KKT,
# time per step) as a library: tests/contract_test.cpp and `ikbench check-solver` run the same
# checks. Linking it replaces the program's malloc family with a counting one (alloc_counter).
add_library(ikb_contract src/alloc_counter.cpp src/checks.cpp src/position_contract.cpp src/robot_problems.cpp
  src/suite.cpp)
add_library(ikb::contract ALIAS ikb_contract)
target_include_directories(ikb_contract PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(ikb_contract PUBLIC ikb::sim ikb::solvers PRIVATE ikb::options)
ikb_precompile(ikb_contract ${IKB_PCH_RUNNER})
