#include "ikb/runner/case_record.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <system_error>

#include "ikb/core/version.hpp"
#include "ikb/runner/metrics.hpp"

namespace ikb {
namespace {

constexpr const char* kMagic = "ikbench-case 1";

// The descriptors of a run (solver, scenario, trajectory, k, period_s, dt, duration, status,
// diverged_reason), as in summary.json.
void append_descriptors(std::string& out, const std::string& solver, const std::string& scenario,
                        const std::string& trajectory, double k, double period, double dt, double duration,
                        const std::string& status, const std::string& diverged_reason) {
  append_csv_field(out, solver), out += ',';
  append_csv_field(out, scenario), out += ',';
  append_csv_field(out, trajectory), out += ',';
  append_csv_number(out, k), out += ',';
  append_csv_number(out, period), out += ',';
  append_csv_number(out, dt), out += ',';
  append_csv_number(out, duration), out += ',';
  append_csv_field(out, status), out += ',';
  append_csv_field(out, diverged_reason);
}

// ",v1,v2...": the metrics of the table whose machine_dependent flag is `timing` (empty fields
// without a summary).
void append_metrics(std::string& out, const Summary* s, bool timing) {
  const auto table = metric_table();
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (table[i].machine_dependent != timing) continue;
    out += ',';
    if (!s) continue;
    if (table[i].kind == MetricKind::count && std::isfinite(s->values.at(i))) out += std::to_string(static_cast<long long>(s->values.at(i)));
    else append_csv_number(out, s->values.at(i));
  }
}

std::string metric_header(bool timing) {
  std::string out;
  for (const auto& m : metric_table())
    if (m.machine_dependent == timing) out += "," + m.key;
  return out;
}

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

}  // namespace

void append_csv_number(std::string& out, double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, res.ptr);
}

void append_csv_field(std::string& out, const std::string& v) {
  if (v.find_first_of(",\"\n") == std::string::npos) {
    out += v;
    return;
  }
  out += '"';
  for (char c : v) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}

void append_csv_value(std::string& out, const std::string& v) {
  double d = 0;
  const auto res = std::from_chars(v.data(), v.data() + v.size(), d);
  if (res.ec == std::errc() && res.ptr == v.data() + v.size() && std::isfinite(d))
    append_csv_number(out, d);
  else
    append_csv_field(out, v);
}

std::string result_columns() { return "solver,scenario,trajectory,k,period_s,dt,duration,status,diverged_reason" + metric_header(false); }
std::string timing_columns() { return metric_header(true); }

CaseRecord record_of(const std::string& id, const Summary& s) {
  CaseRecord r;
  r.id = id;
  append_descriptors(r.row, s.solver, s.scenario, s.trajectory, s.k, s.period_s, s.dt, s.duration, s.status,
                     s.diverged_reason);
  append_metrics(r.row, &s, false);
  append_csv_field(r.timing, s.solver);
  append_metrics(r.timing, &s, true);
  return r;
}

CaseRecord failed_record(const std::string& id, const Scenario& sc, const std::string& solver,
                         const std::string& error) {
  CaseRecord r;
  r.id = id;
  r.failed = true;
  r.error = one_line(error);
  const double k = sc.trajectory_params.has("k") ? sc.trajectory_params.number("k") : NAN;
  append_descriptors(r.row, solver, sc.name, sc.trajectory_type, k, sc.trajectory ? sc.trajectory->period() : NAN,
                     sc.dt, sc.duration, "failed", "");
  append_metrics(r.row, nullptr, false);
  append_csv_field(r.timing, solver);
  append_metrics(r.timing, nullptr, true);
  return r;
}

std::string case_file_text(const CaseRecord& r) {
  std::string out = std::string(kMagic) + "\nid " + r.id + "\nversion " + kVersion + "\nresult " +
                    (r.failed ? "failed" : "done") + "\nrow " + r.row + "\ntiming " + r.timing + "\n";
  if (r.failed) out += "error " + one_line(r.error) + "\n";
  return out;
}

bool parse_case_file(const std::string& text, CaseRecord& out, std::string& why) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != kMagic) return why = "not an ikbench case file", false;
  CaseRecord r;
  bool have_id = false, have_result = false, have_row = false, have_timing = false;
  while (std::getline(in, line)) {
    const auto sp = line.find(' ');
    const std::string key = line.substr(0, sp), value = sp == std::string::npos ? "" : line.substr(sp + 1);
    if (key == "id") r.id = value, have_id = true;
    else if (key == "version") {
      if (value != kVersion) return why = "written by ikbench " + value + ", this is " + kVersion, false;
    } else if (key == "result") {
      if (value != "done" && value != "failed") return why = "result: '" + value + "'", false;
      r.failed = value == "failed", have_result = true;
    } else if (key == "row") r.row = value, have_row = true;
    else if (key == "timing") r.timing = value, have_timing = true;
    else if (key == "error") r.error = value;
    else return why = "unknown line '" + key + "'", false;
  }
  if (!have_id || !have_result || !have_row || !have_timing) return why = "incomplete", false;
  out = std::move(r);
  return true;
}

}  // namespace ikb
