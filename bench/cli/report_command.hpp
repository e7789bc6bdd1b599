#pragma once
// `ikbench report [--out DIR] [--jobs N] [--video]`: reruns the paper's experiments, writes their
// data into DIR/data/ and calls scripts/report.py to turn it into DIR/report.md and figures.
#include <string>

namespace ikb::cli {

struct ReportOptions {
  std::string out = "reports";
  unsigned jobs = 0;   // sweep worker threads; 0: std::thread::hardware_concurrency()
  bool video = false;  // also render an MP4 per solver (default render settings)
};

// Throws InputError ("report: ...") for set-up and script failures; DIR is then left as it was.
int report_command(const ReportOptions& options);

}  // namespace ikb::cli
