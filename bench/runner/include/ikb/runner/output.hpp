#pragma once
// The files other tools read (DESIGN.md "Output formats"): trace.csv and summary.json, written
// under a temporary name and renamed into place, so a failed run leaves nothing half-written.
#include <filesystem>
#include <string>

#include "ikb/runner/run.hpp"

namespace ikb {

// Header of trace.csv: t,q1..q7,dq1..dq7,x,y,z,xd,yd,zd,err,ke (DESIGN.md), then ke_true,err_rot
std::string trace_header();
void write_trace_csv(const std::filesystem::path& file, const std::vector<TraceRow>& trace);
std::string summary_json(const Summary& s);
// DIR/<solver>/trace.csv and DIR/<solver>/summary.json. Throws InputError if DIR is unwritable.
void write_run(const std::filesystem::path& dir, const RunResult& run);

// Writes `content` to `file` through `file`.tmp + rename; throws InputError on failure.
void write_file_atomic(const std::filesystem::path& file, const std::string& content);

}  // namespace ikb
