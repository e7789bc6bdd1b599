# ikb::runner — scenarios (YAML), the solver registry, the step builder, the control loops, the
# metrics table, output files, sweeps, tables.
add_library(ikb_runner
  src/case_id.cpp
  src/case_record.cpp
  src/metrics.cpp
  src/progress.cpp
  src/publish.cpp
  src/output.cpp
  src/param_yaml.cpp
  src/registry.cpp
  src/run.cpp
  src/run_checks.cpp
  src/run_dynamic.cpp
  src/scenario.cpp
  src/shard.cpp
  src/step_builder.cpp
  src/sweep.cpp
  src/sweep_dir.cpp
  src/sweep_merge.cpp
  src/table.cpp
  src/yaml_load.cpp)
add_library(ikb::runner ALIAS ikb_runner)
target_include_directories(ikb_runner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ikb_runner PUBLIC ikb::sim ikb::solvers ikb::trajectories
  PRIVATE ikb::kdl_peers yaml-cpp ikb::options)
