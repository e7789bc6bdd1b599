#include "ikb/runner/table.hpp"

#include <algorithm>
#include <cstdio>

#include "ikb/runner/metrics.hpp"

namespace ikb {

// The columns are the metric-table entries with a `column` header and the rows' scope (tracking,
// or pose reaching), in table order.
std::string comparison_table(const std::vector<Summary>& rows) {
  const auto table = metric_table();
  const MetricScope scope =
      !rows.empty() && rows.front().trajectory == kPoseReaching ? MetricScope::pose_reaching : MetricScope::tracking;
  std::string out = "solver      ";
  char cell[64];
  for (const auto& m : table) {
    if (m.column.empty() || m.scope != scope) continue;
    const int width = std::snprintf(cell, sizeof cell, m.column_format.c_str(), 0.0);
    // headers may hold 2-byte UTF-8 characters (Δ): pad by visible characters
    int visible = 0;
    for (unsigned char c : m.column) visible += (c & 0xC0) != 0x80;
    out += std::string(static_cast<std::size_t>(std::max(1, width + 1 - visible)), ' ') + m.column;
  }
  out += "  status\n";
  for (const auto& s : rows) {
    std::snprintf(cell, sizeof cell, "%-12s", s.solver.c_str());
    out += cell;
    for (std::size_t i = 0; i < table.size(); ++i) {
      if (table[i].column.empty() || table[i].scope != scope) continue;
      std::snprintf(cell, sizeof cell, (" " + table[i].column_format).c_str(), s.values.at(i) * table[i].column_scale);
      out += cell;
    }
    out += "  " + s.status + "\n";
  }
  return out;
}

}  // namespace ikb
