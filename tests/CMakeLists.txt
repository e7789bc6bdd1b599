# ikb tests — GoogleTest, discovered by ctest.
find_package(GTest REQUIRED)
include(GoogleTest)
# robots_test.cpp checks every models/<robot>/ against DH, KDL (through kdl_parser) and urdfdom,
# and its scenarios/<robot>/figure8.yaml;
# orocos_kdl, kdl_parser and urdfdom are found in the top-level CMakeLists.txt.

add_executable(ikb_tests
  bounds_test.cpp
  contract_test.cpp
  divergence_test.cpp
  pdnn_test.cpp
  qp_exact_test.cpp
  dls_test.cpp
  velocity_solvers_test.cpp
  sim_test.cpp
  scenario_test.cpp
  trajectory_test.cpp
  param_spec_test.cpp
  cli_test.cpp
  report_test.cpp
  sweep_test.cpp
  render_test.cpp
  robots_test.cpp
  kdl_peers_test.cpp
  urdf_robot_test.cpp
  pose_reaching_test.cpp
  singular_paths_test.cpp
  arm_reach_test.cpp
  placement_test.cpp
  byte_codec_test.cpp)
target_include_directories(ikb_tests SYSTEM PRIVATE
  ${orocos_kdl_INCLUDE_DIRS} ${kdl_parser_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})
target_link_libraries(ikb_tests PRIVATE nlohmann_json::nlohmann_json ikb::place ikb::contract ikb::micro_recorder ikb::runner ikb::trajectories ikb::render ikb::kdl_peers ikb::sim ikb::solvers mujoco::mujoco
  ${kdl_parser_LIBRARIES} ${orocos_kdl_LIBRARIES} ${urdfdom_LIBRARIES} yaml-cpp GTest::gtest_main ikb::options)
target_compile_definitions(ikb_tests PRIVATE
  IKB_SOURCE_DIR="${IKB_SOURCE_DIR}"
  IKB_MODELS_DIR="${IKB_SOURCE_DIR}/models"
  IKB_CLI="$<TARGET_FILE:ikbench>")
add_dependencies(ikb_tests ikbench)
ikb_precompile(ikb_tests <gtest/gtest.h> ${IKB_PCH_RUNNER})
gtest_discover_tests(ikb_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# Suites whose fixtures run whole simulations (SetUpTestSuite): one ctest per suite, so each
# fixture runs once per suite rather than once per test process as gtest_discover_tests would.
add_executable(ikb_simulation_tests end_to_end_test.cpp dynamic_test.cpp seams_test.cpp)
target_link_libraries(ikb_simulation_tests PRIVATE ikb::runner ikb::micro_recorder ikb::sim ikb::solvers
  mujoco::mujoco GTest::gtest_main ikb::options)
target_compile_definitions(ikb_simulation_tests PRIVATE IKB_SOURCE_DIR="${IKB_SOURCE_DIR}"
  IKB_MODELS_DIR="${IKB_SOURCE_DIR}/models")
ikb_precompile(ikb_simulation_tests <gtest/gtest.h> ${IKB_PCH_RUNNER})
foreach(suite PaperScenario RobotScenario PublishedServo DynamicMode BadDynamicScenario StepBuilder
        SixJointArm MetricsTable)
  add_test(NAME simulation.${suite} COMMAND ikb_simulation_tests "--gtest_filter=${suite}.*:*/${suite}.*")
  set_tests_properties(simulation.${suite} PROPERTIES TIMEOUT 600 LABELS simulation
    FAIL_REGULAR_EXPRESSION "0 tests from 0 test suites")
endforeach()

# Regression gates (issue 5; README "Regression gates"), run by the default ctest too.
# perf: callgrind instruction counts per control step vs bench/baselines/cost.json (+3 % fails);
# exit 77 (skipped) when valgrind is missing or the compiler/build type differs from the baseline's.
# accuracy: summaries of the canonical scenarios vs bench/baselines/accuracy.json.
# Only in Release builds: the baselines are recorded with the release preset.
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  if(TARGET ikb_cost)
    add_test(NAME perf.cost_gate COMMAND /usr/bin/python3 ${IKB_SOURCE_DIR}/scripts/cost_gate.py
      --build-dir ${CMAKE_BINARY_DIR} --ikbench $<TARGET_FILE:ikbench> --jobs 2)
    set_tests_properties(perf.cost_gate PROPERTIES LABELS perf TIMEOUT 900 SKIP_RETURN_CODE 77
      PROCESSORS 2)
  endif()
  add_test(NAME accuracy.golden_summaries COMMAND /usr/bin/python3
    ${IKB_SOURCE_DIR}/scripts/accuracy_gate.py --build-dir ${CMAKE_BINARY_DIR}
    --ikbench $<TARGET_FILE:ikbench> --jobs 2)
  set_tests_properties(accuracy.golden_summaries PROPERTIES LABELS accuracy TIMEOUT 600 PROCESSORS 2)
endif()

# The plotting script of the report (Debian's /usr/bin/python3 with matplotlib).
add_test(NAME report.plot_figures COMMAND bash ${IKB_SOURCE_DIR}/tests/plot_figures_test.sh $<TARGET_FILE:ikbench>)
set_tests_properties(report.plot_figures PROPERTIES LABELS report TIMEOUT 300)
# The figure checks of the report (fast) and the whole report rendered in headless Chromium.
add_test(NAME report.figure_check COMMAND /usr/bin/python3 ${IKB_SOURCE_DIR}/tests/figure_check_test.py)
set_tests_properties(report.figure_check PROPERTIES LABELS report TIMEOUT 120)
add_test(NAME report.html COMMAND bash ${IKB_SOURCE_DIR}/tests/report_html_test.sh $<TARGET_FILE:ikbench>)
set_tests_properties(report.html PROPERTIES LABELS report TIMEOUT 900 SKIP_RETURN_CODE 77)

# Bad inputs (issue 12): every case of tests/bad_inputs/cases.tsv gives its exit code and message,
# in one line, without a crash, a hang or anything half-written.
add_test(NAME bad_inputs.table COMMAND /usr/bin/python3 ${IKB_SOURCE_DIR}/tests/bad_inputs/run_cases.py
  --ikbench $<TARGET_FILE:ikbench> --faulty $<TARGET_FILE:ikb_plugin_faulty>)
set_tests_properties(bad_inputs.table PROPERTIES LABELS bad_inputs TIMEOUT 900)
# Every input that ever crashed the parsers, and the seed corpus, through the fuzz target.
add_test(NAME fuzz.regressions COMMAND ikb_fuzz_replay ${IKB_SOURCE_DIR}/tests/fuzz/regressions
  ${IKB_SOURCE_DIR}/scenarios)
set_tests_properties(fuzz.regressions PROPERTIES LABELS bad_inputs TIMEOUT 300)
# Output folders under faults (rerun, SIGINT/SIGTERM, kill -9, a second writer) for run, sweep,
# render and report: never mixed, stale or left half-written (tests/faults/run_faults.py).
add_test(NAME faults.output_folders COMMAND /usr/bin/python3 ${IKB_SOURCE_DIR}/tests/faults/run_faults.py
  --ikbench $<TARGET_FILE:ikbench> --faulty $<TARGET_FILE:ikb_plugin_faulty>)
set_tests_properties(faults.output_folders PROPERTIES LABELS faults TIMEOUT 600)
# Sweeps through a real single-node Slurm (issue 11): a 4-shard job array and its merge give the
# single-process sweep.csv. Skipped (77) without slurm-wlm/munge or root.
add_test(NAME slurm.sweep_array COMMAND bash ${IKB_SOURCE_DIR}/tests/slurm/slurm_sweep_test.sh $<TARGET_FILE:ikbench>)
set_tests_properties(slurm.sweep_array PROPERTIES LABELS slurm TIMEOUT 120 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
add_test(NAME slurm.bench_array COMMAND bash ${IKB_SOURCE_DIR}/tests/slurm/slurm_bench_test.sh $<TARGET_FILE:ikbench>)
set_tests_properties(slurm.bench_array PROPERTIES LABELS slurm TIMEOUT 240 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

# Plug-ins: the broken one against check-solver, the refused ones against the loader.
add_subdirectory(plugins)
# Adding a solver, a trajectory or a robot folder: the throw-away entries of each kind (tests/seams/).
add_subdirectory(seams)
# The installed package: examples/my_solver built against a temporary prefix only, then
# check-solver and a short run with its plug-in from the prefix's binary.
add_test(NAME install.example COMMAND bash ${IKB_SOURCE_DIR}/tests/install_test.sh ${CMAKE_BINARY_DIR}
  ${IKB_SOURCE_DIR})
set_tests_properties(install.example PROPERTIES LABELS install TIMEOUT 600)

# `ikbench bench` end to end on test URDFs of each shape and a built-in robot, bench.html in Chromium.
add_test(NAME bench.end_to_end COMMAND bash ${IKB_SOURCE_DIR}/tests/bench_test.sh $<TARGET_FILE:ikbench>)
set_tests_properties(bench.end_to_end PROPERTIES LABELS bench TIMEOUT 600 PROCESSORS 2)
# The report's singularity verdict rule on real runs, with a solver made to stall.
add_test(NAME report.verdict_rule COMMAND /usr/bin/python3 ${IKB_SOURCE_DIR}/tests/report_rule_test.py
  --ikbench $<TARGET_FILE:ikbench> --faulty $<TARGET_FILE:ikb_plugin_faulty>)
set_tests_properties(report.verdict_rule PROPERTIES LABELS report TIMEOUT 300)

# README.md and docs/*.md: every ikbench / bash scripts/ command runs (long ones marked and
# skipped), links exist, no machine paths, clock times, hashes or issue numbers, generated blocks
# current (tests/docs_test.py).
add_test(NAME docs.pages COMMAND /usr/bin/python3 ${IKB_SOURCE_DIR}/tests/docs_test.py --build-dir ${CMAKE_BINARY_DIR})
set_tests_properties(docs.pages PROPERTIES LABELS docs TIMEOUT 900 PROCESSORS 2)
