# The broken plug-in of the check-solver tests, and two that the loader must refuse (another
# interface version, no entry point): MODULE libraries against the plug-in headers only, as an
# out-of-tree plug-in is built (the ikbench binary provides the functions they call).
foreach(variant broken wrong_version no_entry)
  add_library(ikb_plugin_${variant} MODULE broken_plugin.cpp)
  target_link_libraries(ikb_plugin_${variant} PRIVATE ikb::plugin ikb::options)
  set_target_properties(ikb_plugin_${variant} PROPERTIES PREFIX "")
endforeach()
# A position solver (pose reaching) as a plug-in.
add_library(ikb_plugin_position MODULE position_plugin.cpp)
target_link_libraries(ikb_plugin_position PRIVATE ikb::plugin ikb::options)
set_target_properties(ikb_plugin_position PROPERTIES PREFIX "")
target_compile_definitions(ikb_plugin_wrong_version PRIVATE IKB_TEST_WRONG_VERSION)
target_compile_definitions(ikb_plugin_no_entry PRIVATE IKB_TEST_NO_ENTRY)

add_test(NAME plugins.check_solver COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/plugin_test.py
  --ikbench $<TARGET_FILE:ikbench> --source ${IKB_SOURCE_DIR}
  --broken $<TARGET_FILE:ikb_plugin_broken> --wrong-version $<TARGET_FILE:ikb_plugin_wrong_version>
  --no-entry $<TARGET_FILE:ikb_plugin_no_entry> --position $<TARGET_FILE:ikb_plugin_position>
  --faulty $<TARGET_FILE:ikb_plugin_faulty>)
set_tests_properties(plugins.check_solver PROPERTIES LABELS plugins TIMEOUT 600)
# Solvers that crash, abort, throw, exit, hang, change the FP environment, are slow, or break the
# contract rarely: the fault tests and the check-solver tests.
add_library(ikb_plugin_faulty MODULE faulty_plugin.cpp)
target_link_libraries(ikb_plugin_faulty PRIVATE ikb::plugin ikb::options)
set_target_properties(ikb_plugin_faulty PROPERTIES PREFIX "")
