#pragma once
// Solvers by name: what `ikbench list` prints and what scenarios and --solver select. The
// catalog is the in-house entries (solvers/src/solver_list.hpp), then the KDL peers, then the
// solvers of plug-ins (ikb/runner/plugins.hpp); each entry is written beside its solver
// (ikb/solvers/solver_entry.hpp). Lives in the runner because it joins the libraries.
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ikb/solvers/position_solver.hpp"
#include "ikb/solvers/solver_entry.hpp"

namespace ikb {

struct Scenario;

std::span<const SolverEntry* const> solver_catalog();
// Appends an entry (a plug-in's; load_plugin checks it first). Not thread-safe: call before any
// run starts. Throws InputError for a name the catalog has.
void add_solver(const SolverEntry& entry);
// nullptr for an unknown name.
const SolverEntry* find_solver(std::string_view name);
// The catalog entry of a solver; throws InputError naming the valid ones for an unknown name.
const SolverEntry& solver_entry(std::string_view name);
bool is_solver(std::string_view name);
// "qp-pdnn, qp-exact, ...": for messages that list the valid choices.
std::string solver_names();
// The solvers that honour ξ±, comma-separated.
std::string bounded_solver_names();
// The `solver_params:` sections (solver names and "kdl"), comma-separated.
std::string solver_sections();

// `names` with each "all" replaced by every solver of the catalog (plug-ins included; for pose
// reaching the position solvers first, then the velocity ones), each name once, in order. What
// a scenario's `solvers: [all]` and a sweep's `solver: [all]` mean.
std::vector<std::string> expand_all_solvers(const std::vector<std::string>& names, bool pose_reaching);

// The solver `name` with the scenario's parameters for it and the robot's facts (n, URDF).
// Throws InputError for an unknown name or a failing factory.
std::unique_ptr<Solver> make_solver(const Scenario& scenario, std::string_view name);

// Pose reaching (task: pose_reaching). The position solvers: the in-house ones
// (solvers/src/position_list.hpp), then KDL's, then the plug-ins'. Every velocity solver of the catalog also takes
// part, iterated by VelocityDriver.
std::span<const PositionSolverEntry* const> position_solver_catalog();
// Appends a plug-in's position solver (as add_solver). Throws InputError for a name either
// catalog has.
void add_position_solver(const PositionSolverEntry& entry);
const PositionSolverEntry* find_position_solver(std::string_view name);
// A position solver or a velocity solver: what a pose-reaching scenario's `solvers:` may name.
bool is_pose_reaching_solver(std::string_view name);
// "bounded-lm, kdl-nr-jl, ..., qp-pdnn, ...": the position solvers, then the velocity ones.
std::string pose_reaching_solver_names();
// The position solver `name` (or the velocity solver `name` in a VelocityDriver with the
// scenario's pose_reaching.driver settings), with the scenario's parameters for it.
std::unique_ptr<PositionSolver> make_position_solver(const Scenario& scenario, std::string_view name);

}  // namespace ikb
