// A plug-in whose solvers fail the way a real one can take a study down (the fault tests of
// tests/faults/run_faults.py and the check-solver tests): each is the minimum-norm θ̇ = J⁺ṙ
// (min_norm.hpp) until its `after`-th call (default 2000), then
//   fault-segv    writes through a null pointer (SIGSEGV);
//   fault-abort   calls std::abort;
//   fault-throw   throws an int (not a std::exception);
//   fault-exit    calls std::exit(0) (the process ends "successfully");
//   fault-hang    spins for ever;
//   fault-stall   returns θ̇ = 0 (stands still while its target moves: longest_stall_s);
// and, from its first call,
//   fault-fpmode  sets the rounding mode upward and flushes denormals (MXCSR), leaving them so;
//   fault-slow    takes 10 ms per call;
//   fault-rarenan returns NaN on one call in 500 (the 250th, 750th, ...);
//   fault-rarealloc allocates on the heap on one call in 64.
#include <cfenv>
#include <chrono>
#include <cstdlib>
#include <limits>
#include <memory>
#include <thread>
#include <xmmintrin.h>

#include "ikb/solvers/plugin.hpp"
#include "min_norm.hpp"

namespace {

enum class Fault { segv, abort, throws, exits, hang, stall, fpmode, slow, rarenan, rarealloc };

class Faulty final : public ikb::Solver {
 public:
  Faulty(Fault f, long long after) : fault_(f), after_(after) {}
  std::string_view name() const override { return "faulty"; }
  ikb::StepResult solve(const ikb::Problem& p, ikb::JointVec& qdot) override {
    ++calls_;
    ikb_test::min_norm(p, qdot);
    const bool due = calls_ >= after_;
    switch (fault_) {
      case Fault::segv:
        if (due) *static_cast<volatile int*>(nullptr) = 1;
        break;
      case Fault::abort:
        if (due) std::abort();
        break;
      case Fault::throws:
        if (due) throw 42;
        break;
      case Fault::exits:
        if (due) std::exit(0);
        break;
      case Fault::hang:
        while (due) spin_ = spin_ + 1;
        break;
      case Fault::stall:
        if (due) qdot.setZero(p.dof());
        break;
      case Fault::fpmode:
        std::fesetround(FE_UPWARD);
        _mm_setcsr(_mm_getcsr() | 0x8040);  // flush to zero, denormals are zero
        break;
      case Fault::slow:
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        break;
      case Fault::rarenan:
        if (calls_ % 500 == 250) qdot.setConstant(p.dof(), std::numeric_limits<double>::quiet_NaN());
        break;
      case Fault::rarealloc:
        if (calls_ % 64 == 0) scratch_ = std::make_unique<double[]>(static_cast<std::size_t>(p.dof()));
        break;
    }
    return {ikb::Status::ok, 1};
  }

 private:
  Fault fault_;
  long long after_, calls_ = 0;
  volatile long long spin_ = 0;
  std::unique_ptr<double[]> scratch_;
};

template <Fault F>
const ikb::SolverEntry& entry(const char* name, const char* what) {
  static const ikb::SolverEntry e{
      .name = name, .description = what, .takes_bounds = false, .kind = ikb::SolverKind::exact, .solves_qp = false,
      .params = {ikb::integer_param("after", 2000, "", "the call from which the fault strikes (crash, hang, exit kinds)",
                                    ikb::at_least(1).at_most(1e12))},
      .make = [](const ikb::ParamSet& ps, const ikb::SolverContext&) -> std::unique_ptr<ikb::Solver> {
        return std::make_unique<Faulty>(F, static_cast<long long>(ps.integer("after")));
      }};
  return e;
}

void register_faulty(ikb::PluginRegistry& r) {
  r.add(entry<Fault::segv>("fault-segv", "minimum-norm θ̇, then a null-pointer write"));
  r.add(entry<Fault::abort>("fault-abort", "minimum-norm θ̇, then std::abort"));
  r.add(entry<Fault::throws>("fault-throw", "minimum-norm θ̇, then throws an int"));
  r.add(entry<Fault::exits>("fault-exit", "minimum-norm θ̇, then std::exit(0)"));
  r.add(entry<Fault::hang>("fault-hang", "minimum-norm θ̇, then spins for ever"));
  r.add(entry<Fault::stall>("fault-stall", "minimum-norm θ̇, then θ̇ = 0 (stands still)"));
  r.add(entry<Fault::fpmode>("fault-fpmode", "minimum-norm θ̇ that sets the rounding mode and MXCSR flags"));
  r.add(entry<Fault::slow>("fault-slow", "minimum-norm θ̇ in 10 ms a call"));
  r.add(entry<Fault::rarenan>("fault-rarenan", "minimum-norm θ̇, NaN once in 500 calls"));
  r.add(entry<Fault::rarealloc>("fault-rarealloc", "minimum-norm θ̇, a heap allocation once in 64 calls"));
}

}  // namespace

IKBENCH_PLUGIN(register_faulty)
