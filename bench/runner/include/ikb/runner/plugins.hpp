#pragma once
// Plug-ins (`--plugin PATH.so`): shared libraries that add solvers to the catalog through the
// versioned entry point of ikb/solvers/plugin.hpp. Loaded before any scenario is read, so the
// loader accepts their names and `solver_params:` sections like the built-in ones.
#include <string>
#include <vector>

namespace ikb {

// Opens PATH, checks its interface version first, then its layout fingerprint, then adds the
// solvers it registers to the catalog. Throws InputError naming PATH for a file that cannot be
// loaded, a missing entry point, another interface version or layout, no solver, an entry
// without a name or factory, or a name or section that the catalog already has. Nothing is
// added unless every entry is good. Never unloaded (entries point into it).
void load_plugin(const std::string& path);

// The solvers added by plug-ins, in load order.
const std::vector<std::string>& plugin_solver_names();

// Where a plug-in solver's code came from: "<file name> <hash of the .so's bytes>" ("" for a
// built-in solver). Part of a sweep case's id, so that a rebuilt plug-in does not reuse the
// case files of the old one.
std::string plugin_origin(const std::string& solver);

}  // namespace ikb
