#pragma once
// A plug-in: a shared library (CMake MODULE) that adds solvers to ikbench without forking it
// (`ikbench run|sweep|report|list|check-solver --plugin PATH.so`). It includes this header,
// writes a SolverEntry per solver (ikb/solvers/solver_entry.hpp) and registers them, and a
// PositionSolverEntry per position solver of pose reaching (ikb/solvers/position_solver.hpp):
//
//   void register_my_solvers(ikb::PluginRegistry& r) { r.add(my_solver_entry()); }
//   IKBENCH_PLUGIN(register_my_solvers)
//
// It links nothing of ikbench: the functions it calls (ParamSet, number_param, ...) are the
// host's, exported by the `ikbench` binary. The host reads the interface version FIRST and
// refuses a plug-in built against another one, then compares the layout fingerprint (a plug-in
// built with other Eigen alignment or another standard library), and only then registers.
#include <cstdint>
#include <string>

#include "ikb/solvers/position_solver.hpp"
#include "ikb/solvers/solver_entry.hpp"

namespace ikb {

// Bump whenever Solver, StepResult, SolverEntry, SolverContext, Problem, ParamSpec, ParamSet,
// Status, PositionSolver, PoseQuery, PoseOutcome, PositionSolverEntry, SerialChain or
// PluginRegistry change layout or meaning, or a host function a plug-in calls changes signature:
// a plug-in is binary code against them.
// 2: SolverEntry::step_ns (0.2.1); 3: position solvers (PluginRegistry::add_position, 0.3.0);
// 4: number_param, integer_param and vector_param take a Range (above(0), at_least(1).at_most(9)).
inline constexpr int kPluginInterfaceVersion = 4;

// The sizes and alignments a plug-in and its host must agree on (catches a mismatch of compiler
// flags, e.g. -march=native changing Eigen's alignment, that the version number cannot).
constexpr std::uint64_t plugin_layout() {
  std::uint64_t h = 1469598103934665603ull;
  for (std::uint64_t v : {sizeof(Problem), alignof(Problem), sizeof(JointVec), alignof(JointVec),
                          sizeof(TaskJacobian), sizeof(SolverEntry), sizeof(SolverContext),
                          sizeof(ParamSpec), sizeof(ParamSet), sizeof(StepResult), sizeof(std::string),
                          sizeof(PoseQuery), alignof(PoseQuery), sizeof(PoseOutcome), sizeof(PositionSolverEntry),
                          sizeof(SerialChain), sizeof(Frame)})
    h = (h ^ v) * 1099511628211ull;
  return h;
}

// What a plug-in registers into. Entries must outlive the process (a function-local static, as
// the built-in entries are): the host never unloads a plug-in.
class PluginRegistry {
 public:
  virtual void add(const SolverEntry& entry) = 0;
  virtual void add_position(const PositionSolverEntry& entry) = 0;

 protected:
  ~PluginRegistry() = default;
};

}  // namespace ikb

// The entry points a plug-in exports, by C name (the host finds them with dlsym).
#define IKBENCH_PLUGIN_VERSION_SYMBOL "ikbench_plugin_interface_version"
#define IKBENCH_PLUGIN_LAYOUT_SYMBOL "ikbench_plugin_layout"
#define IKBENCH_PLUGIN_REGISTER_SYMBOL "ikbench_plugin_register"

// Defines the entry points; `fn` is a void(ikb::PluginRegistry&) function.
#define IKBENCH_PLUGIN(fn)                                                                         \
  extern "C" __attribute__((visibility("default"))) int ikbench_plugin_interface_version() {       \
    return ::ikb::kPluginInterfaceVersion;                                                         \
  }                                                                                                \
  extern "C" __attribute__((visibility("default"))) std::uint64_t ikbench_plugin_layout() {        \
    return ::ikb::plugin_layout();                                                                 \
  }                                                                                                \
  extern "C" __attribute__((visibility("default"))) void ikbench_plugin_register(                  \
      ::ikb::PluginRegistry* registry) {                                                           \
    fn(*registry);                                                                                 \
  }
