# ikbench — the command-line interface.
add_executable(ikbench main.cpp report_command.cpp slurm_script.cpp sweep_command.cpp)
target_link_libraries(ikbench PRIVATE ikb::runner ikb::render CLI11::CLI11 ikb::options)
# `ikbench report` finds scenarios/ and scripts/report.py in the source tree.
target_compile_definitions(ikbench PRIVATE IKB_SOURCE_DIR="${IKB_SOURCE_DIR}")
