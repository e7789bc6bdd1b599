#include "ikb/runner/case_record.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <system_error>

#include "ikb/core/version.hpp"
#include "ikb/runner/case_id.hpp"
#include "ikb/runner/metrics.hpp"

namespace ikb {
namespace {

constexpr const char* kMagic = "ikbench-case 2";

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

namespace {

// Fields of a CSV line (commas outside quotes, + 1).
std::size_t csv_field_count(const std::string& line) {
  std::size_t n = 1;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) ++n;
  }
  return n;
}

}  // namespace

std::string case_file_text(const CaseRecord& r) {
  std::string out = std::string(kMagic) + "\nid " + r.id + "\nversion " + kVersion + "\nresult " +
                    (r.failed ? "failed" : "done") + "\nfields " + std::to_string(csv_field_count(r.row)) + " " +
                    std::to_string(csv_field_count(r.timing)) + "\nrow " + r.row + "\ntiming " + r.timing + "\n";
  if (r.failed) out += "error " + one_line(r.error) + "\n";
  return out + "checksum " + hex16(fnv1a64(out)) + "\n";
}

bool parse_case_file(const std::string& text, CaseRecord& out, std::string& why) {
  // the checksum first: the last line covers every byte before it
  const std::size_t last = text.rfind("\nchecksum ");
  if (text.rfind(kMagic, 0) != 0) return why = "not an ikbench case file of this version (first line is not '" +
                                               std::string(kMagic) + "')", false;
  if (last == std::string::npos || text.back() != '\n' || text.find('\n', last + 1) != text.size() - 1)
    return why = "damaged: no checksum line at its end (cut short, or edited)", false;
  const std::string body = text.substr(0, last + 1), sum = text.substr(last + 10, text.size() - last - 11);
  if (sum != hex16(fnv1a64(body))) return why = "damaged: its checksum does not match its contents (edited?)", false;
  std::istringstream in(body);
  std::string line;
  std::getline(in, line);
  CaseRecord r;
  bool have_id = false, have_result = false, have_row = false, have_timing = false;
  std::size_t row_fields = 0, timing_fields = 0;
  while (std::getline(in, line)) {
    const auto sp = line.find(' ');
    const std::string key = line.substr(0, sp), value = sp == std::string::npos ? "" : line.substr(sp + 1);
    if (key == "id") r.id = value, have_id = true;
    else if (key == "version") {
      if (value != kVersion) return why = "written by ikbench " + value + ", this is " + kVersion, false;
    } else if (key == "result") {
      if (value != "done" && value != "failed") return why = "result: '" + value + "'", false;
      r.failed = value == "failed", have_result = true;
    } else if (key == "fields") {
      std::istringstream f(value);
      f >> row_fields >> timing_fields;
    } else if (key == "row") r.row = value, have_row = true;
    else if (key == "timing") r.timing = value, have_timing = true;
    else if (key == "error") r.error = value;
    else return why = "unknown line '" + key + "'", false;
  }
  if (!have_id || !have_result || !have_row || !have_timing) return why = "incomplete", false;
  const std::size_t want_row = csv_field_count(result_columns()), want_timing = csv_field_count(timing_columns());  // solver + the metrics
  if (row_fields != want_row || csv_field_count(r.row) != want_row)
    return why = "row: " + std::to_string(csv_field_count(r.row)) + " fields, sweep.csv has " +
                 std::to_string(want_row) + " after the swept keys", false;
  if (timing_fields != want_timing || csv_field_count(r.timing) != want_timing)
    return why = "timing: " + std::to_string(csv_field_count(r.timing)) + " fields, expected " +
                 std::to_string(want_timing), false;
  out = std::move(r);
  return true;
}

}  // namespace ikb
