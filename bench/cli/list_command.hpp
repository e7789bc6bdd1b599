#pragma once
// `ikbench list`: the solvers (with --params their parameters), the trajectory types, the
// position solvers; with --json all of it, the robots, the metrics and the scenario keys as one
// JSON document (what scripts and the generated docs read).
namespace ikb::cli {

struct ListOptions {
  bool params = false, trajectories = false, position = false, json = false;
};

int list_command(const ListOptions& o);

}  // namespace ikb::cli
