#pragma once
// The files other tools read (docs/design.md, "Output formats"): trace.csv and summary.json, written
// under a temporary name and renamed into place, so a failed run leaves nothing half-written.
#include <filesystem>
#include <string>

#include "ikb/runner/run.hpp"

namespace ikb {

// Header of trace.csv for n joints: t,q1..qn,dq1..dqn,x,y,z,xd,yd,zd,err,ke,ke_true,err_rot,
// cmd_dq1..cmd_dqn (dq: the realised θ̇, what the metrics use; cmd_dq: the commanded one)
std::string trace_header(int n);
void write_trace_csv(const std::filesystem::path& file, const std::vector<TraceRow>& trace, int n);
// queries.csv of a pose-reaching run: query,solved,claimed,time_s,iterations,restarts,
// position_error,orientation_error,q1..qn (the θ returned).
void write_queries_csv(const std::filesystem::path& file, const std::vector<QueryRow>& queries);
// The descriptors, the status counts, then every metric of metric_table() (null where undefined).
std::string summary_json(const Summary& s);
// DIR/<solver>/trace.csv (queries.csv for pose reaching) and DIR/<solver>/summary.json. Throws InputError if DIR is unwritable.
void write_run(const std::filesystem::path& dir, const RunResult& run);

}  // namespace ikb
