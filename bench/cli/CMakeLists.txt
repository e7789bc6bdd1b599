# ikbench — the command-line interface.
add_executable(ikbench main.cpp bench_command.cpp case_limits.cpp check_solver_command.cpp data_dir.cpp list_command.cpp plugin_option.cpp report_command.cpp
  report_robots.cpp slurm_script.cpp sweep_command.cpp)
target_link_libraries(ikbench PRIVATE ikb::runner ikb::suite ikb::contract CLI11::CLI11 nlohmann_json::nlohmann_json ikb::options)
if(IKB_WITH_RENDER)  # `ikbench render` and the report's stills
  target_link_libraries(ikbench PRIVATE ikb::render)
else()  # the same declarations, each refusing with one line
  target_sources(ikbench PRIVATE render_unavailable.cpp)
  target_include_directories(ikbench PRIVATE ${IKB_SOURCE_DIR}/bench/render/include)
endif()
# Plug-ins link nothing of ikbench: they call the binary's own functions (ParamSet, ...), so the
# binary exports its symbols (-rdynamic).
set_target_properties(ikbench PROPERTIES ENABLE_EXPORTS ON)
# Models, scenarios and scripts: PREFIX/share/ikbench when installed, else the source tree.
target_compile_definitions(ikbench PRIVATE IKB_SOURCE_DIR="${IKB_SOURCE_DIR}")
