# ikb::suite — `ikbench bench ROBOT`: the standard suite placed on a robot (ikb::place), run
# through the sweep machinery (case files, resume, shards), scored by one rule (docs/benchmark.md)
# and written as bench.json and bench.md.
add_library(ikb_suite src/bench_plan.cpp src/bench_score.cpp src/bench_output.cpp)
add_library(ikb::suite ALIAS ikb_suite)
target_include_directories(ikb_suite PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(ikb_suite PUBLIC ikb::runner ikb::place PRIVATE nlohmann_json::nlohmann_json ikb::options)
ikb_precompile(ikb_suite ${IKB_PCH_RUNNER})
