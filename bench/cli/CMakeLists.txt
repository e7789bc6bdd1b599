# ikbench — the command-line interface.
add_executable(ikbench main.cpp)
target_link_libraries(ikbench PRIVATE ikb::runner ikb::render CLI11::CLI11 ikb::options)
