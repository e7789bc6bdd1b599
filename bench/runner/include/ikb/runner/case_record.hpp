#pragma once
// One sweep case's result as it is kept in DIR/cases/<id>.case (written atomically, read back by
// resumed sweeps and by `ikbench merge`), and the CSV text sweep.csv is assembled from:
//
//   ikbench-case 2
//   id 3f2a9c0d11e4b7a5
//   version 0.3.0
//   result done                 (or: failed)
//   fields 44 13                (of row and timing: what sweep.csv's header has)
//   row dls,figure8,figure_eight,0.4,...,ok,62001,...   (sweep.csv after the swept values)
//   timing dls,702.1,641        (sweep_timing.csv after case and the swept values)
//   error ...                   (failed cases only: why, one line)
//   checksum 9c1e...            (FNV-1a 64 of every byte above: a cut or edited file is refused)
//
// A failed case (the run threw: a solver that cannot be built for that grid point, ...) keeps
// its descriptors with status `failed` and empty metric fields. `diverged` is not a failure: it
// is a status with its metrics, like ok.
#include <string>

#include "ikb/runner/run.hpp"
#include "ikb/runner/scenario.hpp"

namespace ikb {

struct CaseRecord {
  std::string id;
  bool failed = false;
  std::string row;
  std::string timing;
  std::string error;
};

// sweep.csv's columns after the swept keys: the descriptors, then the machine-independent metrics.
std::string result_columns();
// sweep_timing.csv's columns after case, the swept keys and solver (",solve_time_ns_mean,...").
std::string timing_columns();

CaseRecord record_of(const std::string& id, const Summary& summary);
CaseRecord failed_record(const std::string& id, const Scenario& scenario, const std::string& solver,
                         const std::string& error);

std::string case_file_text(const CaseRecord& record);
// Parses a case file; false (and `why`) if it is not one of this version, is damaged (checksum),
// or its row or timing has another number of fields than the tables.
bool parse_case_file(const std::string& text, CaseRecord& out, std::string& why);

// CSV helpers: a field quoted when it holds , " or a newline; a swept value (numbers in shortest
// round-trip form, anything else as written); a double in shortest round-trip form.
void append_csv_field(std::string& out, const std::string& v);
void append_csv_value(std::string& out, const std::string& v);
void append_csv_number(std::string& out, double v);

}  // namespace ikb
