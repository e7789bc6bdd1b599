#include "ikb/runner/registry.hpp"

#include <algorithm>
#include <vector>

#include "ikb/core/error.hpp"
#if IKB_WITH_KDL
#include "ikb/kdl/kdl_peers.hpp"
#include "ikb/kdl/kdl_position.hpp"
#endif
#include "ikb/runner/scenario.hpp"

namespace ikb {
namespace {

std::string join_names(bool (*keep)(const SolverEntry&)) {
  std::string out;
  for (const auto* s : solver_catalog())
    if (keep(*s)) out += (out.empty() ? "" : ", ") + s->name;
  return out;
}

// The in-house entries, the KDL peers, then what plug-ins add (set up before any run starts).
std::vector<const SolverEntry*>& catalog() {
  static std::vector<const SolverEntry*> all = [] {
    std::vector<const SolverEntry*> v(builtin_solvers().begin(), builtin_solvers().end());
#if IKB_WITH_KDL
    v.insert(v.end(), kdl_solvers().begin(), kdl_solvers().end());
#endif
    return v;
  }();
  return all;
}

}  // namespace

std::span<const SolverEntry* const> solver_catalog() { return catalog(); }

void add_solver(const SolverEntry& entry) {
  if (find_solver(entry.name)) throw InputError("solver '" + entry.name + "' is already defined");
  catalog().push_back(&entry);
}

const SolverEntry* find_solver(std::string_view name) {
  for (const auto* s : solver_catalog())
    if (s->name == name) return s;
  return nullptr;
}

const SolverEntry& solver_entry(std::string_view name) {
  if (const auto* s = find_solver(name)) return *s;
  throw InputError("unknown solver '" + std::string(name) + "'; valid: " + solver_names());
}

bool is_solver(std::string_view name) { return find_solver(name) != nullptr; }

std::string solver_names() {
  return join_names([](const SolverEntry&) { return true; });
}

std::vector<std::string> expand_all_solvers(const std::vector<std::string>& names, bool pose_reaching) {
  std::vector<std::string> all;
  if (pose_reaching)
    for (const auto* e : position_solver_catalog()) all.push_back(e->name);
  for (const auto* e : solver_catalog()) all.push_back(e->name);
  std::vector<std::string> out;
  for (const auto& n : names)
    for (const auto& x : n == "all" ? all : std::vector<std::string>{n})
      if (std::find(out.begin(), out.end(), x) == out.end()) out.push_back(x);
  return out;
}

std::string bounded_solver_names() {
  return join_names([](const SolverEntry& s) { return s.takes_bounds; });
}

std::string solver_sections() {
  std::string out;
  std::vector<std::string> seen;
  for (const auto* s : solver_catalog()) {
    if (std::find(seen.begin(), seen.end(), s->section_name()) != seen.end()) continue;
    seen.push_back(s->section_name());
    out += (out.empty() ? "" : ", ") + s->section_name();
  }
  return out;
}

std::unique_ptr<Solver> make_solver(const Scenario& sc, std::string_view name) {
  const SolverEntry& entry = solver_entry(name);
  try {
    return entry.make(sc.params_for(entry.section_name()), SolverContext{sc.dof, sc.urdf, sc.ee_offset});
  } catch (const ParamError& e) {
    throw InputError(sc.file + ": solver_params." + entry.section_name() + "." + e.key() + ": " + e.what());
  }
}

namespace {
std::vector<const PositionSolverEntry*>& position_catalog() {
  static std::vector<const PositionSolverEntry*> all = [] {
    std::vector<const PositionSolverEntry*> v(builtin_position_solvers().begin(), builtin_position_solvers().end());
#if IKB_WITH_KDL
    v.insert(v.end(), kdl_position_solvers().begin(), kdl_position_solvers().end());
#endif
    return v;
  }();
  return all;
}
}  // namespace

std::span<const PositionSolverEntry* const> position_solver_catalog() { return position_catalog(); }

void add_position_solver(const PositionSolverEntry& entry) {
  if (find_solver(entry.name) || find_position_solver(entry.name))
    throw InputError("solver '" + entry.name + "' is already defined");
  position_catalog().push_back(&entry);
}

const PositionSolverEntry* find_position_solver(std::string_view name) {
  for (const auto* s : position_solver_catalog())
    if (s->name == name) return s;
  return nullptr;
}

bool is_pose_reaching_solver(std::string_view name) { return find_position_solver(name) || is_solver(name); }

std::string pose_reaching_solver_names() {
  std::string out;
  for (const auto* s : position_solver_catalog()) out += (out.empty() ? "" : ", ") + s->name;
  return out + ", " + solver_names();
}

std::unique_ptr<PositionSolver> make_position_solver(const Scenario& sc, std::string_view name) {
  const PositionSolverEntry* entry = find_position_solver(name);
  if (!entry) return std::make_unique<VelocityDriver>(make_solver(sc, name), sc.pose_reaching.driver);
  try {
    return entry->make(sc.params_for(entry->section_name()), SolverContext{sc.dof, sc.urdf, sc.ee_offset});
  } catch (const ParamError& e) {
    throw InputError(sc.file + ": solver_params." + entry->section_name() + "." + e.key() + ": " + e.what());
  }
}

}  // namespace ikb
