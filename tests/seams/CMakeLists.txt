# The seam test: ikbench_seam_probe is ikbench's own objects linked with the two catalogs compiled
# again with one registration line each (probe_list.hpp) and the throw-away entries' files. Its
# catalog objects come first, so the libraries' catalog objects are not linked.
add_executable(ikbench_seam_probe ${IKB_SOURCE_DIR}/solvers/src/catalog.cpp
  ${IKB_SOURCE_DIR}/bench/trajectories/src/catalog.cpp probe_solver.cpp probe_trajectory.cpp)
target_compile_definitions(ikbench_seam_probe PRIVATE IKB_EXTRA_LIST="${CMAKE_CURRENT_SOURCE_DIR}/probe_list.hpp")
target_link_libraries(ikbench_seam_probe PRIVATE ikb_cli_objects)
set_target_properties(ikbench_seam_probe PROPERTIES ENABLE_EXPORTS ON)

add_test(NAME seams.add_a_thing COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/seams_test.sh
  $<TARGET_FILE:ikbench_seam_probe> $<TARGET_FILE:ikbench> ${CMAKE_BINARY_DIR} ${IKB_SOURCE_DIR})
set_tests_properties(seams.add_a_thing PROPERTIES LABELS seams TIMEOUT 300)
