# ikbench — the command-line interface. Its objects are one OBJECT library so that the seam test's
# probe binary (tests/seams/) is the same program linked with two catalogs compiled again.
add_library(ikb_cli_objects OBJECT main.cpp bench_command.cpp case_limits.cpp check_solver_command.cpp data_dir.cpp
  list_command.cpp plugin_option.cpp report_command.cpp report_robots.cpp slurm_script.cpp sweep_command.cpp)
target_link_libraries(ikb_cli_objects PUBLIC ikb::runner ikb::suite ikb::contract CLI11::CLI11 nlohmann_json::nlohmann_json
  ikb::options)
if(IKB_WITH_RENDER)  # `ikbench render` and the report's stills
  target_link_libraries(ikb_cli_objects PUBLIC ikb::render)
else()  # the same declarations, each refusing with one line
  target_sources(ikb_cli_objects PRIVATE render_unavailable.cpp)
  target_include_directories(ikb_cli_objects PUBLIC ${IKB_SOURCE_DIR}/bench/render/include)
endif()
# Models, scenarios and scripts: PREFIX/share/ikbench when installed, else the source tree.
target_compile_definitions(ikb_cli_objects PRIVATE IKB_SOURCE_DIR="${IKB_SOURCE_DIR}")

add_executable(ikbench)
target_link_libraries(ikbench PRIVATE ikb_cli_objects)
# Plug-ins link nothing of ikbench: they call the binary's own functions (ParamSet, ...), so the
# binary exports its symbols (-rdynamic).
set_target_properties(ikbench PROPERTIES ENABLE_EXPORTS ON)
ikb_precompile(ikb_cli_objects <CLI/CLI.hpp> ${IKB_PCH_RUNNER})
