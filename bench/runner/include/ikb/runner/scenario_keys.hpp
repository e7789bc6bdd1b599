#pragma once
// Every key of a scenario file outside `trajectory:`'s type keys and `solver_params:` (those are
// declared by the trajectory and solver catalogs): what docs/scenarios.md and `ikbench list
// --json` print. tests/scenario_test.cpp checks it against the keys the loader reads.
#include <set>
#include <span>
#include <string>

namespace ikb {

struct ScenarioKey {
  std::string key{};    // dotted: "dynamic.noise_std"
  std::string unit{};   // "s", "1/s", "rad", "" for none
  std::string def{};    // the default as a scenario would spell it; "" = required or none
  std::string allowed{};  // what the loader accepts
  std::string meaning{};  // one line, with the paper's equation where there is one
};

std::span<const ScenarioKey> scenario_keys();

// docs/scenarios.md: the keys as tables by section (Markdown, generated; the test compares).
std::string scenario_docs();

// The dotted keys the loader asks for while loading `path` (a test hook: a key read but not in
// scenario_keys(), or listed but never read, is drift).
std::set<std::string> keys_read_by_loader(const std::string& path);

}  // namespace ikb
