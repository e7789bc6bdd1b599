# ikb::solvers — the IK solvers: linear algebra only (Eigen), no MuJoCo. Every src/*.cpp: a new
# solver is its files plus its line in src/solver_list.hpp, nothing here.
file(GLOB ikb_solver_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ikb_solvers ${ikb_solver_sources})
add_library(ikb::solvers ALIAS ikb_solvers)
target_include_directories(ikb_solvers PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(ikb_solvers PUBLIC ikb::core PRIVATE ikb::options)

# ikb::plugin — what a plug-in (a MODULE library, ikb/solvers/plugin.hpp) compiles against: the
# headers of core and solvers and Eigen, no library: the `ikbench` binary that loads it provides
# the functions (it exports its symbols). Installed as ikbench::plugin.
add_library(ikb_plugin INTERFACE)
add_library(ikb::plugin ALIAS ikb_plugin)
target_include_directories(ikb_plugin INTERFACE $<BUILD_INTERFACE:${IKB_SOURCE_DIR}/core/include>
  $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/core/include> $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(ikb_plugin INTERFACE Eigen3::Eigen)
target_compile_features(ikb_plugin INTERFACE cxx_std_20)
# The plug-in must see Eigen's types with the host's alignment (plugin_layout() checks it).
if(IKB_NATIVE)
  target_compile_options(ikb_plugin INTERFACE -march=native)
endif()
ikb_precompile(ikb_solvers ${IKB_PCH_EIGEN})
