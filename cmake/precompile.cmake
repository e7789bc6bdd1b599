# Precompiled headers: the third-party headers that most files of a target include, parsed once
# per target instead of once per file (Eigen, yaml-cpp, nlohmann-json, MuJoCo, CLI11, GoogleTest
# and Google Benchmark are most of each file's compile time). IKB_PCH=OFF compiles without them
# (the debug preset does, so that a file that forgets an include still fails somewhere).
option(IKB_PCH "Precompile the heavy third-party headers of each target" ON)

set(IKB_PCH_STD <algorithm> <cmath> <functional> <map> <memory> <string> <vector>)
set(IKB_PCH_EIGEN <Eigen/Dense> ${IKB_PCH_STD})
set(IKB_PCH_RUNNER <Eigen/Dense> <yaml-cpp/yaml.h> <nlohmann/json.hpp> <mujoco/mujoco.h> <filesystem> ${IKB_PCH_STD})

# ikb_precompile(TARGET HEADER...): HEADER... precompiled for TARGET (when IKB_PCH is on).
function(ikb_precompile target)
  if(IKB_PCH)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()
