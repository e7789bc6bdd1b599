// The trajectory catalog: every type's entry, in the order of the list below. Adding a type =
// its file in src/ (the class and `const TrajectoryEntry& NAME_entry()`) + one X(NAME) line here;
// CMakeLists.txt needs nothing (it compiles every src/*.cpp).
#include <algorithm>
#include <array>

#include "ikb/trajectories/orientation.hpp"
#include "ikb/trajectories/trajectory.hpp"
#include "placement.hpp"

// IKB_EXTRA_LIST names a header that adds lines (the seam test's throw-away type, tests/seams/).
#ifdef IKB_EXTRA_LIST
#include IKB_EXTRA_LIST
#endif
#ifndef IKB_EXTRA_TRAJECTORY_TYPES
#define IKB_EXTRA_TRAJECTORY_TYPES(X)
#endif
#define IKB_TRAJECTORY_TYPES(X) \
  X(figure_eight)               \
  X(circle)                     \
  X(line)                       \
  X(lissajous)                  \
  X(waypoints)                  \
  IKB_EXTRA_TRAJECTORY_TYPES(X)

namespace ikb {

#define IKB_DECLARE_ENTRY(name) const TrajectoryEntry& name##_entry();
IKB_TRAJECTORY_TYPES(IKB_DECLARE_ENTRY)
#undef IKB_DECLARE_ENTRY

namespace {

bool declares(const TrajectoryEntry& e, const std::string& key) {
  return std::any_of(e.params.begin(), e.params.end(), [&](const ParamSpec& s) { return s.key == key; });
}

// A type's entry as the catalog lists it: its keys, then the placement keys it does not declare.
TrajectoryEntry with_placement(const TrajectoryEntry& own) {
  TrajectoryEntry e = own;
  for (const ParamSpec& s : placement_params())
    if (!declares(own, s.key)) e.params.push_back(s);
  return e;
}

}  // namespace

std::span<const TrajectoryEntry* const> trajectory_catalog() {
#define IKB_ENTRY_COPY(name) with_placement(name##_entry()),
  static const std::array kEntries{IKB_TRAJECTORY_TYPES(IKB_ENTRY_COPY)};
#undef IKB_ENTRY_COPY
  static const auto kCatalog = [] {
    std::array<const TrajectoryEntry*, kEntries.size()> out{};
    for (std::size_t i = 0; i < kEntries.size(); ++i) out[i] = &kEntries[i];
    return out;
  }();
  return kCatalog;
}

const TrajectoryEntry* find_trajectory(std::string_view type) {
  const auto catalog = trajectory_catalog();
  const auto it =
      std::find_if(catalog.begin(), catalog.end(), [&](const TrajectoryEntry* e) { return e->type == type; });
  return it == catalog.end() ? nullptr : *it;
}

std::string trajectory_types() {
  std::string out;
  for (const TrajectoryEntry* e : trajectory_catalog()) out += (out.empty() ? "" : ", ") + e->type;
  return out;
}

std::unique_ptr<Trajectory> make_trajectory(const TrajectoryEntry& entry, const ParamSet& params) {
  check_params(entry.params, params);
  // a type that declares `center` itself (circle, lissajous) has it at the midpoint of its path
  const auto own = std::find_if(entry.params.begin(), entry.params.end(),
                                [](const ParamSpec& s) { return s.key == "center"; });
  const bool own_center = own != entry.params.end() && !own->def.empty();
  return place_trajectory(entry.make(params), params, own_center);
}


std::string trajectory_docs() {
  std::string out =
      "# Trajectories\n\n"
      "<!-- Generated from the catalog by ikb::trajectory_docs() (bench/trajectories/src/catalog.cpp);\n"
      "     tests/trajectory_test.cpp fails when this file differs from it. -->\n\n"
      "The desired path r_d(t) of the flange is the scenario's `trajectory:` section. `type` is one "
      "of " + trajectory_types() + "; the other keys are the type's, below. A key left out takes its "
      "default; a required key has none. Every type also takes `center`, `scale` and `rotation`, which "
      "move, size and turn its path as a rigid body about the midpoint of its bounding box over one "
      "period: r = c + s·R·(r₀ − b₀) (`ikbench place` writes them for a robot). Time t starts at 0 "
      "after the approach phase.\n";
  const auto key_table = [&](const std::vector<ParamSpec>& params) {
    out += "| key | unit | default | allowed | meaning |\n|---|---|---|---|---|\n";
    for (const ParamSpec& s : params) {
      const std::string def = s.default_text();
      out += "| `" + s.key + "` | " + s.unit + " | " + (s.required ? "required" : def.empty() ? "none" : def) + " | " +
             markdown_cell(s.allowed()) + " | " + markdown_cell(s.description) + " |\n";
    }
  };
  for (const TrajectoryEntry* e : trajectory_catalog()) {
    out += "\n## " + e->type + "\n\n" + e->description + "\n\n";
    key_table(e->params);
  }
  out +=
      "\n## orientation (any type)\n\n"
      "`trajectory.orientation:` adds an orientation path to any type; it needs `task: pose`, which "
      "then tracks it (without it the pose task holds the start orientation). R_d(t) = Rot(a, φ(t)) · "
      "R_start with φ(t) = angle · (1 − cos(2πt/period))/2 (at rest at 0, `angle` at period/2, back "
      "at period), a the unit `axis` in the world or in the flange's start frame; ω_d = φ̇ a and "
      "ω̇_d = φ̈ a are fed forward (velocity level: ω_d + g·e_rot; acceleration level: ω̇_d + "
      "kd(ω_d − ω) + kp·e_rot). R_d = R_start during the approach.\n\n";
  key_table(orientation_params());
  return out;
}

}  // namespace ikb
