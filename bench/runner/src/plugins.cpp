#include "ikb/runner/plugins.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <utility>

#include "ikb/core/error.hpp"
#include "ikb/core/version.hpp"
#include "ikb/runner/case_id.hpp"
#include "ikb/runner/registry.hpp"
#include "ikb/solvers/plugin.hpp"

namespace ikb {
namespace {

std::vector<std::string>& names() {
  static std::vector<std::string> n;
  return n;
}

std::map<std::string, std::string>& origins() {  // solver -> plugin_origin
  static std::map<std::string, std::string> o;
  return o;
}

struct Collector final : PluginRegistry {
  std::vector<const SolverEntry*> entries;
  std::vector<const PositionSolverEntry*> positions;
  void add(const SolverEntry& e) override { entries.push_back(&e); }
  void add_position(const PositionSolverEntry& e) override { positions.push_back(&e); }
};

// A name the catalogs (velocity and position) or the entries before `i` of this plug-in have.
template <class Entry>
bool taken(const std::string& name, const std::vector<const Entry*>& entries, std::size_t i) {
  return find_solver(name) || find_position_solver(name) ||
         std::any_of(entries.begin(), entries.begin() + static_cast<std::ptrdiff_t>(i),
                     [&](const Entry* o) { return o->name == name; });
}

// Closes the library unless release()d (on every refusal).
struct Handle {
  void* h;
  ~Handle() {
    if (h) dlclose(h);
  }
  void* release() { return std::exchange(h, nullptr); }
};

template <class Fn>
Fn symbol(void* h, const char* name) {
  return reinterpret_cast<Fn>(dlsym(h, name));
}

}  // namespace

void load_plugin(const std::string& path) {
  auto fail = [&](const std::string& what) { throw InputError("--plugin " + path + ": " + what); };
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) fail("no such file");
  // An absolute path: dlopen would otherwise search the library path for a bare name.
  const std::string abs = std::filesystem::absolute(path).string();
  Handle lib{dlopen(abs.c_str(), RTLD_NOW | RTLD_LOCAL)};
  if (!lib.h) fail(std::string("cannot load: ") + dlerror());

  const auto version = symbol<int (*)()>(lib.h, IKBENCH_PLUGIN_VERSION_SYMBOL);
  if (!version)
    fail("not an ikbench plug-in: no " IKBENCH_PLUGIN_VERSION_SYMBOL "() (declare one with IKBENCH_PLUGIN(fn) from "
         "ikb/solvers/plugin.hpp)");
  if (const int v = version(); v != kPluginInterfaceVersion)
    fail("built against plug-in interface version " + std::to_string(v) + ", this ikbench " + kVersion + " has " +
         std::to_string(kPluginInterfaceVersion) + ": rebuild it against this ikbench's headers");
  const auto layout = symbol<std::uint64_t (*)()>(lib.h, IKBENCH_PLUGIN_LAYOUT_SYMBOL);
  if (!layout) fail("no " IKBENCH_PLUGIN_LAYOUT_SYMBOL "() (declare the entry points with IKBENCH_PLUGIN(fn))");
  if (layout() != plugin_layout())
    fail("built with other type layouts (compiler flags such as -march, or another standard library) than this "
         "ikbench: rebuild it with the flags of its ikbenchConfig.cmake");
  const auto reg = symbol<void (*)(PluginRegistry*)>(lib.h, IKBENCH_PLUGIN_REGISTER_SYMBOL);
  if (!reg) fail("no " IKBENCH_PLUGIN_REGISTER_SYMBOL "() (declare the entry points with IKBENCH_PLUGIN(fn))");

  Collector c;
  try {
    reg(&c);
  } catch (const std::exception& e) {
    fail(std::string("registration failed: ") + e.what());
  }
  if (c.entries.empty() && c.positions.empty()) fail("registers no solver");
  std::vector<std::string> sections;
  for (const auto* s : solver_catalog()) sections.push_back(s->section_name());
  for (const auto* s : position_solver_catalog()) sections.push_back(s->section_name());
  // The checks every entry gets, velocity or position (Entry: SolverEntry or PositionSolverEntry).
  auto check_entry = [&](const auto& e, const auto& entries, std::size_t i) {
    if (e.name.empty()) fail("a solver entry has an empty name");
    if (!e.make) fail("solver '" + e.name + "' has no factory (make)");
    if (taken(e.name, entries, i))
      fail("solver '" + e.name + "' is already defined; the catalog has: " + pose_reaching_solver_names());
    if (std::find(sections.begin(), sections.end(), e.section_name()) != sections.end())
      fail("solver '" + e.name + "': solver_params section '" + e.section_name() + "' is already taken");
    if (!e.section.empty() && (find_solver(e.section) || find_position_solver(e.section)))
      fail("solver '" + e.name + "': section '" + e.section + "' is another solver's name");
  };
  for (std::size_t i = 0; i < c.entries.size(); ++i) {
    check_entry(*c.entries[i], c.entries, i);
    if (c.entries[i]->settle_calls < 1) fail("solver '" + c.entries[i]->name + "': settle_calls must be >= 1");
  }
  for (std::size_t i = 0; i < c.positions.size(); ++i) {
    check_entry(*c.positions[i], c.positions, i);
    if (std::any_of(c.entries.begin(), c.entries.end(), [&](const SolverEntry* o) { return o->name == c.positions[i]->name; }))
      fail("solver '" + c.positions[i]->name + "' is already defined in this plug-in");
  }
  // Sections may be shared within the plug-in (as the KDL peers share "kdl").
  const std::string origin = std::filesystem::path(path).filename().string() + " " + file_hash(path);
  for (const auto* e : c.entries) {
    add_solver(*e);
    names().push_back(e->name);
    origins()[e->name] = origin;
  }
  for (const auto* e : c.positions) {
    add_position_solver(*e);
    names().push_back(e->name);
    origins()[e->name] = origin;
  }
  lib.release();
}

const std::vector<std::string>& plugin_solver_names() { return names(); }

std::string plugin_origin(const std::string& solver) {
  const auto it = origins().find(solver);
  return it == origins().end() ? std::string() : it->second;
}

}  // namespace ikb
