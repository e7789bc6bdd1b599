#include "ikb/runner/table.hpp"

#include <cstdio>
#include <numbers>

namespace ikb {

std::string comparison_table(const std::vector<Summary>& rows) {
  std::string out;
  char line[256];
  // Δ is two bytes in UTF-8: the header is written out, not padded by printf.
  out += "solver         Δr[mm]  peak[mm] mean KE[J] margin[deg]  pos viol  vel viol  solve[ns]"
         "    p99[ns]  status\n";
  for (const auto& s : rows) {
    std::snprintf(line, sizeof line, "%-12s %8.3f %9.3f %10.5f %11.2f %9lld %9lld %10.0f %10.0f  %s\n",
                  s.solver.c_str(), 1e3 * s.mean_error_m, 1e3 * s.max_error_m,
                  s.mean_kinetic_energy, s.min_limit_margin_rad * 180.0 / std::numbers::pi,
                  s.position_limit_violations, s.velocity_limit_violations, s.solve_time_ns_mean,
                  s.solve_time_ns_p99, s.status.c_str());
    out += line;
  }
  return out;
}

}  // namespace ikb
