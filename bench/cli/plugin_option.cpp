#include "plugin_option.hpp"

#include "ikb/runner/plugins.hpp"

namespace ikb::cli {

void add_plugin_option(CLI::App& subcommand, std::vector<std::string>& paths) {
  subcommand.add_option("--plugin", paths,
                        "Shared library adding solvers (repeatable; built with IKBENCH_PLUGIN, see "
                        "examples/my_solver)");
}

void load_plugins(const std::vector<std::string>& paths) {
  for (const auto& p : paths) load_plugin(p);
}

}  // namespace ikb::cli
