# ikb::runner — scenarios (YAML), the solver registry, the step builder, the control loops, the
# metrics table, output files, sweeps, tables.
add_library(ikb_runner
  src/byte_codec.cpp
  src/case_id.cpp
  src/case_record.cpp
  src/isolation.cpp
  src/metrics.cpp
  src/progress.cpp
  src/publish.cpp
  src/output.cpp
  src/param_yaml.cpp
  src/plugins.cpp
  src/registry.cpp
  src/robots.cpp
  src/run.cpp
  src/run_pose_reaching.cpp
  src/run_checks.cpp
  src/run_dynamic.cpp
  src/scenario.cpp
  src/scenario_keys.cpp
  src/shard.cpp
  src/step_builder.cpp
  src/sweep.cpp
  src/sweep_dir.cpp
  src/sweep_merge.cpp
  src/table.cpp
  src/yaml_load.cpp)
add_library(ikb::runner ALIAS ikb_runner)
target_include_directories(ikb_runner PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(ikb_runner PUBLIC ikb::sim ikb::solvers ikb::trajectories
  PRIVATE yaml-cpp ${CMAKE_DL_LIBS} ikb::options $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)  # header-only
if(IKB_WITH_KDL)  # the registry lists the KDL peers
  target_link_libraries(ikb_runner PRIVATE ikb::kdl_peers)
  target_compile_definitions(ikb_runner PRIVATE IKB_WITH_KDL=1)
endif()
ikb_precompile(ikb_runner ${IKB_PCH_RUNNER})
