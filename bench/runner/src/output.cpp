#include "ikb/runner/output.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <system_error>

#include "ikb/core/atomic_file.hpp"
#include "ikb/core/error.hpp"
#include "ikb/runner/metrics.hpp"

namespace ikb {
namespace fs = std::filesystem;
namespace {

// Shortest decimal that reads back to the same double.
void append(std::string& out, double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, res.ptr);
}

[[noreturn]] void io_error(const fs::path& file, const std::string& what) {
  throw OutputError(file.string() + ": " + what);
}

}  // namespace

std::string trace_header(int n) {
  std::string h = "t";
  for (int i = 1; i <= n; ++i) h += ",q" + std::to_string(i);
  for (int i = 1; i <= n; ++i) h += ",dq" + std::to_string(i);
  h += ",x,y,z,xd,yd,zd,err,ke,ke_true,err_rot";
  for (int i = 1; i <= n; ++i) h += ",cmd_dq" + std::to_string(i);
  return h;
}

void write_trace_csv(const fs::path& file, const std::vector<TraceRow>& trace, int n) {
  std::string out = trace_header(n) + "\n";
  out.reserve(out.size() + trace.size() * 420);
  for (const auto& r : trace) {
    append(out, r.t);
    for (int i = 0; i < n; ++i) out += ',', append(out, r.q(i));
    for (int i = 0; i < n; ++i) out += ',', append(out, r.dq(i));
    for (int i = 0; i < 3; ++i) out += ',', append(out, r.x(i));
    for (int i = 0; i < 3; ++i) out += ',', append(out, r.xd(i));
    out += ',', append(out, r.err);
    out += ',', append(out, r.ke);
    out += ',', append(out, r.ke_true);
    out += ',', append(out, r.err_rot);
    for (int i = 0; i < n; ++i) out += ',', append(out, r.dq_cmd.size() == n ? r.dq_cmd(i) : r.dq(i));
    out += '\n';
  }
  write_file_atomic(file, out);
}

void write_queries_csv(const fs::path& file, const std::vector<QueryRow>& queries) {
  const int n = queries.empty() ? 0 : static_cast<int>(queries.front().q.size());
  std::string out = "query,solved,claimed,time_s,iterations,restarts,position_error,orientation_error";
  for (int i = 1; i <= n; ++i) out += ",q" + std::to_string(i);
  out += '\n';
  for (const QueryRow& r : queries) {
    out += std::to_string(r.index) + (r.solved ? ",1" : ",0") + (r.claimed ? ",1," : ",0,");
    append(out, r.time_s);
    out.append(",").append(std::to_string(r.iterations)).append(",").append(std::to_string(r.restarts)).append(",");
    append(out, r.position_error);
    out += ',';
    append(out, r.orientation_error);
    for (int i = 0; i < n; ++i) {
      out += ',';
      append(out, r.q(i));
    }
    out += '\n';
  }
  write_file_atomic(file, out);
}

std::string summary_json(const Summary& s) {
  using nlohmann::ordered_json;
  const auto text_or_null = [](const std::string& v) { return v.empty() ? ordered_json() : ordered_json(v); };
  ordered_json j{{"solver", s.solver}, {"scenario", s.scenario}, {"trajectory", s.trajectory}};
  j["k"] = s.k;  // NaN (no k) is written as null
  j["period_s"] = s.period_s;
  j["dt"] = s.dt;
  j["duration"] = s.duration;
  j["status"] = s.status;
  j["diverged_reason"] = text_or_null(s.diverged_reason);
  ordered_json& counts = j["status_counts"] = ordered_json::object();
  for (int i = 0; i < kStatusCount; ++i)
    counts[std::string(to_string(static_cast<Status>(i)))] = s.status_counts[static_cast<std::size_t>(i)];
  const auto table = metric_table();
  for (std::size_t i = 0; i < table.size(); ++i) {
    const double v = s.values.at(i);
    // counts as integers (62000, not 62000.0); NaN and ±inf as null
    if (table[i].kind == MetricKind::count && std::isfinite(v) && std::abs(v) < 9e15)
      j[table[i].key] = static_cast<long long>(v);
    else
      j[table[i].key] = v;
  }
  return j.dump(2) + "\n";
}

void write_run(const fs::path& dir, const RunResult& run) {
  const fs::path sub = dir / run.summary.solver;
  std::error_code ec;
  fs::create_directories(sub, ec);
  if (ec) io_error(sub, "cannot create output folder: " + ec.message());
  if (run.summary.trajectory == kPoseReaching)
    write_queries_csv(sub / "queries.csv", run.queries);
  else
    write_trace_csv(sub / "trace.csv", run.trace, run.trace.empty() ? 0 : static_cast<int>(run.trace.front().q.size()));
  write_file_atomic(sub / "summary.json", summary_json(run.summary));
}

}  // namespace ikb
