#include "ikb/runner/output.hpp"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <memory>
#include <system_error>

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

void append_json(std::string& out, const char* key, double v, bool last = false) {
  out += "  \"";
  out += key;
  out += "\": ";
  if (std::isfinite(v)) append(out, v); else out += "null";
  out += last ? "\n" : ",\n";
}

// A string value, escaped; "" is written as null when `empty_is_null`.
void append_json(std::string& out, const char* key, const std::string& v, bool empty_is_null = false) {
  out += "  \"";
  out += key;
  out += "\": ";
  if (empty_is_null && v.empty()) {
    out += "null,\n";
    return;
  }
  out += '"';
  for (const char c : v) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  out += "\",\n";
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

void write_file_atomic(const fs::path& file, const std::string& content) {
  const fs::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) io_error(file, "cannot open for writing");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      io_error(file, "write failed (disk full?)");
    }
  }
  std::error_code ec;
  fs::rename(tmp, file, ec);
  if (ec) {
    fs::remove(tmp, ec);
    io_error(file, "cannot rename into place: " + ec.message());
  }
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
  std::string out = "{\n";
  append_json(out, "solver", s.solver);
  append_json(out, "scenario", s.scenario);
  append_json(out, "trajectory", s.trajectory);
  append_json(out, "k", s.k);
  append_json(out, "period_s", s.period_s);
  append_json(out, "dt", s.dt);
  append_json(out, "duration", s.duration);
  append_json(out, "status", s.status);
  append_json(out, "diverged_reason", s.diverged_reason, true);
  out += "  \"status_counts\": {";
  for (int i = 0; i < kStatusCount; ++i) {
    out += i ? ", \"" : "\"";
    out += to_string(static_cast<Status>(i));
    out += "\": " + std::to_string(s.status_counts[static_cast<std::size_t>(i)]);
  }
  out += "},\n";
  const auto table = metric_table();
  for (std::size_t i = 0; i < table.size(); ++i)
    append_json(out, table[i].key.c_str(), s.values.at(i), i + 1 == table.size());
  return out + "}\n";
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
