# Microbenchmarks (Google Benchmark, with IKB_BUILD_BENCHMARKS).
# ikb::micro_recorder: the recorded figure-eight Problem sequence and the full control step,
# shared with the perf gate and the tests (always built).
add_library(ikb_micro_recorder problem_recorder.cpp)
add_library(ikb::micro_recorder ALIAS ikb_micro_recorder)
target_include_directories(ikb_micro_recorder PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ikb_micro_recorder PUBLIC ikb::runner ikb::sim ikb::solvers PRIVATE ikb::options)

if(NOT IKB_BUILD_BENCHMARKS)
  return()
endif()
find_package(benchmark REQUIRED)
# ikb::qp_sets: the recorded QP sets of qp_sets.hpp, for BM_QpSet and the cost gate's qp-set cases
add_library(ikb_qp_sets qp_sets.cpp)
add_library(ikb::qp_sets ALIAS ikb_qp_sets)
target_include_directories(ikb_qp_sets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ikb_qp_sets PUBLIC ikb::micro_recorder ikb::solvers PRIVATE ikb::runner ikb::sim ikb::options)
add_executable(ikb_micro micro_main.cpp case_bench.cpp qp_bench.cpp)
# qp_bench.cpp reuses the tests' problems (tests/test_problems.hpp) and the contract's KKT residual
target_include_directories(ikb_micro PRIVATE ${IKB_SOURCE_DIR}/tests)
target_link_libraries(ikb_micro PRIVATE ikb::contract ikb::micro_recorder ikb::qp_sets ikb::kdl_peers ikb::runner
  benchmark::benchmark ikb::options)
target_compile_definitions(ikb_micro PRIVATE IKB_SOURCE_DIR="${IKB_SOURCE_DIR}")
ikb_precompile(ikb_micro <benchmark/benchmark.h> ${IKB_PCH_RUNNER})
