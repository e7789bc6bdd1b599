// A plug-in whose solvers each break one clause of the contract on purpose (check-solver must
// fail exactly that check and pass the others), built three ways (tests/plugins/CMakeLists.txt):
// the plug-in itself, one declaring another interface version, one without entry points.
// Every solver is the minimum-norm solution θ̇ = J⁺ṙ (SVD, σ < 1e-6 σ_max cut), exact where J
// has full row rank:
//   broken-bounds  says it honours ξ± (takes_bounds) but ignores them;
//   broken-alloc   allocates a scratch buffer on the heap in every step;
//   broken-nan     returns NaN where J loses rank instead of a bounded θ̇.
#include <limits>
#include <memory>

#include "ikb/solvers/plugin.hpp"
#include "min_norm.hpp"

#if !defined(IKB_TEST_WRONG_VERSION) && !defined(IKB_TEST_NO_ENTRY)  // the refused ones: no solver
namespace {

enum class Breaks { bounds, alloc, nan };

class Broken final : public ikb::Solver {
 public:
  Broken(Breaks b, double scale) : breaks_(b), scale_(scale) {}
  std::string_view name() const override { return "broken"; }
  ikb::StepResult solve(const ikb::Problem& p, ikb::JointVec& qdot) override {
    const bool singular = ikb_test::min_norm(p, qdot, scale_);
    if (breaks_ == Breaks::nan && singular) {
      qdot.setConstant(p.dof(), std::numeric_limits<double>::quiet_NaN());
      return {ikb::Status::ok, 1};  // and not even reported as diverged
    }
    if (breaks_ == Breaks::alloc) scratch_ = std::make_unique<double[]>(static_cast<std::size_t>(p.dof()));
    return {ikb::Status::ok, 1};
  }

 private:
  Breaks breaks_;
  double scale_;
  std::unique_ptr<double[]> scratch_;
};

template <Breaks B>
const ikb::SolverEntry& entry(const char* name, const char* what, bool takes_bounds) {
  static const ikb::SolverEntry e{
      .name = name, .description = what, .takes_bounds = takes_bounds, .kind = ikb::SolverKind::exact,
      .solves_qp = false,
      .params = {ikb::number_param("scale", 1.0, "", "factor on θ̇ (1: the minimum-norm solution)", ikb::above(0).at_most(10))},
      .make = [](const ikb::ParamSet& ps, const ikb::SolverContext&) -> std::unique_ptr<ikb::Solver> {
        return std::make_unique<Broken>(B, ps.number("scale"));
      }};
  return e;
}

void register_broken(ikb::PluginRegistry& r) {
  r.add(entry<Breaks::bounds>("broken-bounds", "minimum-norm θ̇ that claims to honour ξ± and does not", true));
  r.add(entry<Breaks::alloc>("broken-alloc", "minimum-norm θ̇ with a heap allocation per step", false));
  r.add(entry<Breaks::nan>("broken-nan", "minimum-norm θ̇, NaN at a singular J", false));
}

}  // namespace

IKBENCH_PLUGIN(register_broken)
#elif defined(IKB_TEST_WRONG_VERSION)
extern "C" __attribute__((visibility("default"))) int ikbench_plugin_interface_version() {
  return ikb::kPluginInterfaceVersion + 1;
}
extern "C" __attribute__((visibility("default"))) void ikbench_plugin_register(ikb::PluginRegistry*) {
  __builtin_trap();  // must never be called: the version is checked first
}
#else
// No entry point: a shared library that is not an ikbench plug-in.
extern "C" __attribute__((visibility("default"))) int not_a_plugin() { return 0; }
#endif
