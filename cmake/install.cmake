# `cmake --install BUILD --prefix P`: what a user needs to write a plug-in or a program against
# ikbench, and to run `P/bin/ikbench` without the source tree:
#   P/bin/ikbench                       (finds its data in P/share/ikbench)
#   P/include/ikb/...                   headers of core, solvers, sim, trajectories, runner, contract
#   P/lib/libikb_*.a                    the libraries (static)
#   P/lib/cmake/ikbench/                ikbenchConfig.cmake, ikbenchConfigVersion.cmake, targets
#   P/share/ikbench/{models,scenarios,scripts}
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(ikb_exported ikb_options ikb_core ikb_solvers ikb_plugin ikb_trajectories ikb_sim ikb_runner ikb_contract)
set(ikb_header_dirs core/include solvers/include sim/include bench/trajectories/include bench/runner/include
    bench/contract/include)
if(IKB_WITH_KDL)
  list(APPEND ikb_exported ikb_kdl_peers)
  list(APPEND ikb_header_dirs solvers/kdl/include)
endif()
# ikbench::core, ikbench::solvers, ... (ikb_options travels along: the libraries link it privately).
foreach(t ${ikb_exported})
  string(REGEX REPLACE "^ikb_" "" short ${t})
  set_target_properties(${t} PROPERTIES EXPORT_NAME ${short})
endforeach()
set_target_properties(ikbench PROPERTIES EXPORT_NAME ikbench)

install(TARGETS ${ikb_exported} ikbench EXPORT ikbenchTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(d ${ikb_header_dirs})
  install(DIRECTORY ${d}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(DIRECTORY ${CMAKE_BINARY_DIR}/core/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})  # version.hpp

# Data: the binary looks for share/ikbench beside its bin/ (bench/cli/data_dir.cpp).
set(IKB_INSTALL_DATADIR ${CMAKE_INSTALL_DATAROOTDIR}/ikbench)
install(DIRECTORY models scenarios DESTINATION ${IKB_INSTALL_DATADIR})
install(DIRECTORY docs DESTINATION ${IKB_INSTALL_DATADIR})  # the pages the help names
install(FILES README.md DESTINATION ${IKB_INSTALL_DATADIR})
install(FILES scripts/report.py scripts/report_data.py scripts/report_measures.py scripts/report_figures.py
  scripts/report_findings.py scripts/report_paper.py scripts/report_beyond.py scripts/report_document.py
  scripts/report_robots.py scripts/pose_reaching_table.py scripts/plot_figures.py scripts/figure_check.py
  DESTINATION ${IKB_INSTALL_DATADIR}/scripts)

set(ikb_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/ikbench)
install(EXPORT ikbenchTargets NAMESPACE ikbench:: DESTINATION ${ikb_cmake_dir})
configure_package_config_file(cmake/ikbenchConfig.cmake.in ${CMAKE_BINARY_DIR}/ikbenchConfig.cmake
  INSTALL_DESTINATION ${ikb_cmake_dir} PATH_VARS IKB_INSTALL_DATADIR)
# 0.x: a minor release may change the API, so find_package(ikbench 0.3) accepts 0.3.* only.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/ikbenchConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/ikbenchConfig.cmake ${CMAKE_BINARY_DIR}/ikbenchConfigVersion.cmake
  DESTINATION ${ikb_cmake_dir})
