#pragma once
// The identity of a sweep case (docs/design.md, "Sweeps"): a 64-bit FNV-1a hash, printed as 16
// hex digits, of the case's canonical text: ikbench's version, the columns of sweep.csv and
// sweep_timing.csv, then every field of the fully resolved scenario that the run depends on, one
// `key=value` line each, numbers in shortest round-trip form. Left out: the scenario's file path,
// max_trace_mb (a memory guard) and the parameter sections of the other solvers. The model is
// named by its file name and a hash of the compiled MuJoCo model (mj_saveModel: included files and
// meshes count, where the checkout lives does not); the URDF by its name and a hash of its bytes.
// So the same case gets the same id whatever the thread count, the shard, the order or spelling of
// the grid file (0.1 or 1e-1) or the machine, and a new version or metric column gives new ids.
#include <cstdint>
#include <string>
#include <string_view>

#include "ikb/runner/scenario.hpp"

namespace ikb {

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = 0xcbf29ce484222325ull);
std::string hex16(std::uint64_t v);

// The canonical text described above (what the id hashes). Throws InputError if the model or the
// URDF cannot be read.
std::string case_canonical_text(const Scenario& scenario, const std::string& solver);
std::string case_id(const Scenario& scenario, const std::string& solver);

// The hash of a file's bytes (16 hex digits); cached per path for the process. Throws InputError.
std::string file_hash(const std::string& path);

}  // namespace ikb
