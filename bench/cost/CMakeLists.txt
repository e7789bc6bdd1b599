# ikb_cost — the deterministic cost gate's workload (issue 5): replays the recorded figure-eight
# Problem sequence (ikb::micro_recorder, recorded before the measured region) through one solver,
# or through the full control step, between CALLGRIND_START/STOP_INSTRUMENTATION, so that
# `valgrind --tool=callgrind --instr-atstart=no` counts the solver steps only.
# scripts/cost_gate.py runs it; baselines in bench/baselines/cost.json.
add_executable(ikb_cost cost_main.cpp)
target_link_libraries(ikb_cost PRIVATE ikb::micro_recorder ikb::qp_sets ikb::runner ikb::sim ikb::solvers ikb::options nlohmann_json::nlohmann_json)
# What the baseline depends on, printed by `ikb_cost --info` (compiler version, build type, flags).
string(TOUPPER "${CMAKE_BUILD_TYPE}" _ikb_cost_bt)
target_compile_definitions(ikb_cost PRIVATE IKB_SOURCE_DIR="${IKB_SOURCE_DIR}"
  IKB_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  IKB_CXX_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_ikb_cost_bt}} $<$<BOOL:${IKB_NATIVE}>:-march=native>")
if(EXISTS /usr/include/valgrind/callgrind.h)
  target_compile_definitions(ikb_cost PRIVATE IKB_HAVE_CALLGRIND=1)
endif()
